faultline_test(sim_physics_test SOURCES physics_test.cc LIBS faultline::sim)
