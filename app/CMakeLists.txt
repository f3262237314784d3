add_subdirectory(cli)
if(BEDLAB_WITH_VIEWS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
