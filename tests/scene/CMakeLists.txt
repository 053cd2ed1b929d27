# Tests of core/scene: the camera and the flight path.
skyrender_add_gtest(scene_tests SOURCES camera_flight_test.cpp LIBS sr_render)
