# View tests: pure helpers, headless OSMesa rendering (DISPLAY unset), visual regression,
# and the GUI driven under Xvfb.
add_executable(ui_render_probe render_probe.cpp)
target_link_libraries(ui_render_probe PRIVATE bedlab_headless)
