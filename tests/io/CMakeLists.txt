trajkit_add_test(io_tests SOURCES test_robot_file.cpp test_yaml_value.cpp LIBS trajkit::io_model LABELS io)
# URDF import/export through kinematics and dynamics.
if(TARGET trajkit_dynamics)
  trajkit_add_test(urdf_tests SOURCES test_urdf.cpp LIBS trajkit::io_model trajkit::dynamics LABELS io)
endif()
# URDF collision geometry through the collision module (FCL).
if(TARGET trajkit_collision)
  trajkit_add_test(urdf_geometry_tests SOURCES test_urdf_geometry.cpp LIBS trajkit::io_model trajkit::collision fcl LABELS io)
endif()
# The identification-data CSV reader of the io kinds (bounded resampling).
trajkit_add_test(io_data_tests SOURCES test_measured_csv.cpp LIBS trajkit::io LABELS io)
target_include_directories(io_data_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/io/src)
