trajkit_add_module(model DEPS trajkit::core)
