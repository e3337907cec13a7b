trajkit_add_test(test_dynamics
  SOURCES test_reference.cpp test_consistency.cpp test_regressor.cpp test_jet.cpp test_bad_input.cpp test_friction.cpp
          test_rnea_derivatives.cpp
  LIBS trajkit::dynamics
  LABELS dynamics)
# Separate binary: it interposes malloc to prove the workspace overloads do not allocate. Not in
# a sanitizer build, whose allocator the interposed malloc would replace (it crashes there).
if(NOT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_DEBUG}" MATCHES "sanitize=address")
  trajkit_add_test(test_dynamics_no_allocation
    SOURCES test_no_allocation.cpp
    LIBS trajkit::dynamics
    LABELS dynamics)
endif()
# Catalogue models through the dynamics (needs the io_model library of the lead's io module).
if(TARGET trajkit_io_model)
  trajkit_add_test(test_dynamics_catalogue
    SOURCES test_catalogue.cpp
    LIBS trajkit::dynamics trajkit::io_model
    LABELS dynamics)
endif()
# The general joint form (origin + axis) against DH rows, through kinematics and dynamics.
trajkit_add_test(test_dynamics_general_joints
  SOURCES test_general_joints.cpp
  LIBS trajkit::dynamics
  LABELS dynamics)
