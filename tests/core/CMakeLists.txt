trajkit_add_test(core_tests
  SOURCES
    test_rotation_frame.cpp
    test_axis_angle.cpp
    test_euler_rpy.cpp
    test_trig_equation.cpp
    test_frame_graph.cpp
    test_linalg.cpp
    test_jet.cpp
    test_parse_number.cpp
    test_format.cpp
  LIBS trajkit::core
  LABELS core)
