# bedlab: the Qt 6 GUI (never links bedlab_headless: its GLX shims would hijack real GLX).
add_executable(bedlab main.cpp gui_options.cpp scripted_runs.cpp)
target_compile_options(bedlab PRIVATE -Wall -Wextra)
target_compile_definitions(bedlab PRIVATE
  BEDLAB_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../resources/scenes")
target_link_libraries(bedlab PRIVATE bedlab_qt)
