# Views (VTK), OSMesa headless renderer and Qt 6 widgets: see docs/rendering-on-debian.md.
#   bedlab_views    VTK scene description (particles, gas slice, overlays, chart); no Qt, no GL context
#   bedlab_headless OSMesa host (+ GLX shims for Debian's GLX-only GLEW); headless binaries only
#   bedlab_qt       Qt 6 widgets hosting the same scene (QOpenGLWidget + vtkGenericOpenGLRenderWindow)
find_package(MPI REQUIRED COMPONENTS C)  # Debian's VTK links MPI::MPI_C
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2 InteractionStyle
  RenderingFreeType RenderingAnnotation IOImage ViewsContext2D ChartsCore
  RenderingContext2D RenderingContextOpenGL2 FiltersSources ImagingCore)
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets OpenGL Test)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)

set(BEDLAB_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font for VTK text (fonts-dejavu-core)")
set(bedlab_vtk_modules
  VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingAnnotation VTK::IOImage
  VTK::ViewsContext2D VTK::ChartsCore VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  VTK::FiltersSources VTK::ImagingCore)

# --- views: one scene description drawn by both hosts -------------------------------------
file(GLOB views_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/views/*.cpp)
add_library(bedlab_views STATIC ${views_srcs})
target_include_directories(bedlab_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bedlab_views PRIVATE -Wall -Wextra)
target_compile_definitions(bedlab_views PRIVATE BEDLAB_FONT_FILE="${BEDLAB_FONT_FILE}")
target_link_libraries(bedlab_views PUBLIC bedlab_base ${bedlab_vtk_modules})
target_link_libraries(bedlab_views PUBLIC bedlab_io)  # run_track.cpp reads saved runs
vtk_module_autoinit(TARGETS bedlab_views MODULES ${bedlab_vtk_modules})

# --- headless: OSMesa, no X at all ---------------------------------------------------------
file(GLOB headless_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/headless/*.cpp)
add_library(bedlab_headless STATIC ${headless_srcs})
target_include_directories(bedlab_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_options(bedlab_headless PRIVATE -Wall -Wextra)
target_link_libraries(bedlab_headless PUBLIC bedlab_views)
# libOSMesa must come ahead of VTK (and libGL) on the link line so that gl* bind to OSMesa:
# link options are placed before all libraries (--no-as-needed: the toolchain links
# --as-needed, which would drop the early -lOSMesa). The GLX shims (glx_shims.cpp) are defined in
# the executable and exported so that GLEW (a shared library) binds to them, not to libGLX.
target_link_options(bedlab_headless INTERFACE
  "LINKER:--push-state,--no-as-needed" ${OSMESA_LDFLAGS} "LINKER:--pop-state"
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glXGetProcAddress"
  "LINKER:--export-dynamic-symbol=glXGetCurrentDisplay"
  "LINKER:--export-dynamic-symbol=glXQueryVersion"
  "LINKER:--export-dynamic-symbol=glXGetClientString"
  "LINKER:--export-dynamic-symbol=glXQueryExtensionsString")
target_link_libraries(bedlab_headless PRIVATE ${OSMESA_LINK_LIBRARIES})
vtk_module_autoinit(TARGETS bedlab_headless MODULES ${bedlab_vtk_modules})

# --- Qt 6 widgets (GUI only; never linked with bedlab_headless) -----------------------------
file(GLOB qt_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/qt/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/qt/*.h)
add_library(bedlab_qt STATIC ${qt_srcs})
set_target_properties(bedlab_qt PROPERTIES AUTOMOC ON)
target_include_directories(bedlab_qt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bedlab_qt PRIVATE -Wall -Wextra)
target_link_libraries(bedlab_qt PUBLIC bedlab_views bedlab_runner
                      Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL)
if(TARGET bedlab_io)
  target_link_libraries(bedlab_qt PUBLIC bedlab_io)
endif()
vtk_module_autoinit(TARGETS bedlab_qt MODULES ${bedlab_vtk_modules})
