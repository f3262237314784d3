# The core/ module graph check (core/module_graph.cmake) over the real tree, and over a fixture
# whose dem/ file includes engine/ (an upward arrow): the check must name that include.
set(graph_args -DBEDLAB_GRAPH_RULES=${PROJECT_BINARY_DIR}/core/module_graph_rules.cmake
               -DBEDLAB_GRAPH_STAMP=${CMAKE_CURRENT_BINARY_DIR}/module_graph_test.stamp)
add_test(NAME module_graph.core_has_no_upward_include
         COMMAND ${CMAKE_COMMAND} ${graph_args} -DBEDLAB_CORE_DIR=${PROJECT_SOURCE_DIR}/core
                 -P ${PROJECT_SOURCE_DIR}/core/module_graph.cmake)
add_test(NAME module_graph.upward_include_is_refused
         COMMAND ${CMAKE_COMMAND} ${graph_args} -DBEDLAB_CORE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/upward_fixture
                 -P ${PROJECT_SOURCE_DIR}/core/module_graph.cmake)
set_tests_properties(module_graph.upward_include_is_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "dem/upward\\.h: #include \"engine/simulation\\.h\": module dem may include only")
set_tests_properties(module_graph.core_has_no_upward_include module_graph.upward_include_is_refused
  PROPERTIES LABELS "module_graph")
