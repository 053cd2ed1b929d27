# Tests of core/render: the ray-cast pass (frame_cast.cpp, which drives the tracer) against a
# straightforward reference of the same rays (kinds and distances to the bit), and the frame.
skyrender_add_gtest(frame_cast_tests SOURCES frame_cast_test.cpp LIBS sr_render)
skyrender_add_gtest(render_tests SOURCES frame_render_test.cpp LIBS sr_render)
skyrender_add_gtest(frame_writer_tests SOURCES frame_writer_test.cpp LIBS sr_render)
