faultline_test(sim_physics_test SOURCES physics_test.cc LIBS faultline::sim)
# Plain configuration: planar poses, parameter validation.
faultline_test(sim_world_config_test SOURCES world_config_test.cc LIBS faultline::sim)
# Episodes of the bundled scenarios need the scenario loader, which lives in tools/.
if(TARGET faultline_tools)
  faultline_test(sim_episode_test SOURCES episode_test.cc LIBS faultline_tools)
  faultline_test(sim_scenario_loader_test SOURCES scenario_loader_test.cc LIBS faultline_tools)
  faultline_test(sim_faults_test SOURCES faults_test.cc LIBS faultline_tools)
endif()
