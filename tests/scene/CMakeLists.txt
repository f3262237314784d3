add_executable(test_scene test_bad_scenes.cpp test_inlet_schedule.cpp test_shipped_scenes.cpp)
target_link_libraries(test_scene PRIVATE bedlab_scene GTest::gtest_main)
gtest_discover_tests(test_scene PROPERTIES LABELS "scene")
# docs/scene.md is generated (bedlab-cli scene doc): fails when the page is stale.
if(TARGET bedlab-cli)
  add_test(NAME scene.doc_is_fresh
           COMMAND sh -c "\"$1\" scene doc | diff -u \"$2\" - && echo docs/scene.md is fresh"
                   sh $<TARGET_FILE:bedlab-cli> ${PROJECT_SOURCE_DIR}/docs/scene.md)
  set_tests_properties(scene.doc_is_fresh PROPERTIES LABELS "scene")
endif()
