auvplan_test(compare_test SOURCES folders_test.cpp image_test.cpp json_test.cpp render_test.cpp
  DEPS auvplan_compare)
