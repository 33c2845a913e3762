file(GLOB render_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
auvplan_test(render_test SOURCES ${render_tests} render_test_util.cpp DEPS auvplan_render)
