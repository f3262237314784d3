# The module floor plan of core/, checked at configure time and again on every build.
#
# bedlab_module(name [DEPS module...] [LIBS target...]) adds the static library bedlab_<name>
# from core/<name>/*.cpp (an INTERFACE library when the folder has headers only). Two rules make
# the graph a stack of floors without loops:
#   1. DEPS may name only modules declared before this one (the order of the bedlab_module()
#      lines in core/CMakeLists.txt is the floor plan, bottom first): an upward arrow or a loop
#      is a configure error.
#   2. A file in core/<name>/ may #include "X/..." only for X = name or a module that its DEPS
#      reach (directly or through their DEPS): an include the DEPS do not declare is an error,
#      so the CMake targets state the real dependencies.
# Rule 2 runs at configure time and, through the target bedlab_module_graph, whenever a file
# under core/ changes (cmake -P on this file with BEDLAB_GRAPH_RULES set).

# Writes the error for every #include in `files` (of module `module`) outside `allowed`.
function(bedlab_scan_includes module allowed root files out_var)
  set(errors "")
  foreach(f ${files})
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*$" "\\1" inc "${line}")
      file(RELATIVE_PATH rel "${root}" "${f}")
      if(inc MATCHES "^\\.\\./" OR inc MATCHES "/\\.\\./")
        string(APPEND errors "  core/${rel}: #include \"${inc}\" leaves its folder; include \"module/file.h\"\n")
      elseif(inc MATCHES "^([^/]+)/")
        set(target_module "${CMAKE_MATCH_1}")
        if(NOT target_module STREQUAL module)
          list(FIND allowed "${target_module}" found)
          if(found EQUAL -1)
            string(REPLACE ";" ", " allowed_text "${allowed}")
            string(APPEND errors "  core/${rel}: #include \"${inc}\": module ${module} may include only ${module}/ and ${allowed_text} (its DEPS in core/CMakeLists.txt)\n")
          endif()
        endif()
      endif()
    endforeach()
  endforeach()
  set(${out_var} "${errors}" PARENT_SCOPE)
endfunction()

if(CMAKE_SCRIPT_MODE_FILE)
  # Build-time re-check: the rules were written at configure time.
  include("${BEDLAB_GRAPH_RULES}")
  set(all_errors "")
  foreach(m ${BEDLAB_MODULES})
    file(GLOB_RECURSE files "${BEDLAB_CORE_DIR}/${m}/*.h" "${BEDLAB_CORE_DIR}/${m}/*.cpp")
    bedlab_scan_includes(${m} "${BEDLAB_REACH_${m}}" "${BEDLAB_CORE_DIR}" "${files}" errors)
    string(APPEND all_errors "${errors}")
  endforeach()
  if(all_errors)
    message(FATAL_ERROR "core/ module graph: an include runs outside the declared dependencies:\n${all_errors}")
  endif()
  file(TOUCH "${BEDLAB_GRAPH_STAMP}")
  return()
endif()

set_property(GLOBAL PROPERTY BEDLAB_MODULES "")

function(bedlab_module name)
  cmake_parse_arguments(M "" "" "DEPS;LIBS" ${ARGN})
  get_property(declared GLOBAL PROPERTY BEDLAB_MODULES)
  set(reach "")
  set(dep_targets "")
  foreach(d ${M_DEPS})
    list(FIND declared "${d}" found)
    if(found EQUAL -1)
      message(FATAL_ERROR "core/CMakeLists.txt: bedlab_module(${name}) DEPS ${d}, which is not declared on an earlier line. "
                          "A module may depend only on modules declared before it (bottom floor first); "
                          "this would be an upward arrow or a loop.")
    endif()
    get_property(dep_reach GLOBAL PROPERTY BEDLAB_REACH_${d})
    list(APPEND reach ${d} ${dep_reach})
    list(APPEND dep_targets bedlab_${d})
  endforeach()
  list(REMOVE_DUPLICATES reach)
  set_property(GLOBAL PROPERTY BEDLAB_REACH_${name} "${reach}")
  set_property(GLOBAL APPEND PROPERTY BEDLAB_MODULES ${name})

  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  bedlab_scan_includes(${name} "${reach}" "${CMAKE_CURRENT_SOURCE_DIR}" "${files}" errors)
  if(errors)
    message(FATAL_ERROR "core/ module graph: an include runs outside the declared dependencies:\n${errors}")
  endif()

  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  set(target bedlab_${name})
  if(srcs)
    add_library(${target} STATIC ${srcs})
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    target_link_libraries(${target} PUBLIC bedlab_base ${dep_targets} ${M_LIBS})
    add_dependencies(${target} bedlab_module_graph)
  else()
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE bedlab_base ${dep_targets} ${M_LIBS})
  endif()
endfunction()

# After the last bedlab_module(): the rules for the build-time re-check.
function(bedlab_module_graph_rules)
  get_property(modules GLOBAL PROPERTY BEDLAB_MODULES)
  set(rules "set(BEDLAB_MODULES \"${modules}\")\n")
  set(all_files "")
  foreach(m ${modules})
    get_property(reach GLOBAL PROPERTY BEDLAB_REACH_${m})
    string(APPEND rules "set(BEDLAB_REACH_${m} \"${reach}\")\n")
    file(GLOB_RECURSE files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*.cpp)
    list(APPEND all_files ${files})
  endforeach()
  set(rules_file ${CMAKE_CURRENT_BINARY_DIR}/module_graph_rules.cmake)
  file(WRITE ${rules_file} "${rules}")
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/module_graph.stamp)
  add_custom_command(OUTPUT ${stamp}
                     COMMAND ${CMAKE_COMMAND} -DBEDLAB_GRAPH_RULES=${rules_file} -DBEDLAB_CORE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                             -DBEDLAB_GRAPH_STAMP=${stamp} -P ${CMAKE_CURRENT_SOURCE_DIR}/module_graph.cmake
                     DEPENDS ${all_files} ${rules_file} ${CMAKE_CURRENT_SOURCE_DIR}/module_graph.cmake
                     COMMENT "Checking the core/ module graph" VERBATIM)
  add_custom_target(bedlab_module_graph DEPENDS ${stamp})
endfunction()
