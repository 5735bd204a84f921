faultline_test(sim_physics_test SOURCES physics_test.cc LIBS faultline::sim)
# Plain configuration: planar poses, parameter validation.
faultline_test(sim_world_config_test SOURCES world_config_test.cc LIBS faultline::sim)
