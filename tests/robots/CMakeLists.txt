faultline_test(robots_urdf_loader_test SOURCES urdf_loader_test.cc LIBS faultline::robots)
faultline_test(robots_kinematics_test SOURCES kinematics_test.cc LIBS faultline::robots)
