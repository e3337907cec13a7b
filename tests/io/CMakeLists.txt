trajkit_add_test(io_tests SOURCES test_robot_file.cpp test_yaml_value.cpp LIBS trajkit::io_model)
