# Checks the include graph against cmake/modules.cmake: run as
#   cmake -DBTCHECK_SOURCE_DIR=<repo> -P cmake/check_layering.cmake
# (the `layering` test does). Fails, naming file:line and the edge, when
#   - a module's table names a module listed after it (the table itself would allow a cycle),
#   - a folder of src/ or include/btcheck/ is no module of the table,
#   - a file includes a module its module may not use,
#   - a public header includes a header of src/ (users of the library only have include/),
#   - a file includes another module's private header (src/<module>/), unless that module has
#     no public headers at all (json),
#   - an include climbs out of its folder with "../".
# The build already refuses most of these (each module compiles against its own include tree);
# this also covers headers that no source includes, and says what is wrong in one list.
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/modules.cmake)
set(root ${BTCHECK_SOURCE_DIR})
set(problems "")

set(earlier "")
foreach(module IN LISTS BTCHECK_MODULES)
  foreach(used IN LISTS BTCHECK_MODULE_USES_${module})
    if(NOT used IN_LIST earlier)
      list(APPEND problems "cmake/modules.cmake: `${module}` uses `${used}`, which is not listed before it")
    endif()
  endforeach()
  list(APPEND earlier ${module})
endforeach()

file(GLOB folders LIST_DIRECTORIES true RELATIVE ${root} ${root}/src/* ${root}/include/btcheck/*)
foreach(folder IN LISTS folders)
  if(IS_DIRECTORY ${root}/${folder})
    get_filename_component(name ${folder} NAME)
    if(NOT name IN_LIST BTCHECK_MODULES)
      list(APPEND problems "${folder}: a folder that is no module of cmake/modules.cmake")
    endif()
  endif()
endforeach()

set(edges 0)
foreach(module IN LISTS BTCHECK_MODULES)
  btcheck_module_closure(${module} allowed)
  list(APPEND allowed ${module})
  file(GLOB_RECURSE files RELATIVE ${root} ${root}/src/${module}/*.cpp ${root}/src/${module}/*.hpp
       ${root}/include/btcheck/${module}/*.hpp)
  foreach(file IN LISTS files)
    string(FIND ${file} "include/" public_pos)
    file(STRINGS ${root}/${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*" "\\1" target "${line}")
      math(EXPR edges "${edges} + 1")
      if(target MATCHES "\\.\\./")
        list(APPEND problems "${file}: \"${target}\" climbs out of its folder")
        continue()
      endif()
      set(private_header FALSE)
      if(target MATCHES "^btcheck/([^/]+)/")
        set(used ${CMAKE_MATCH_1})
      elseif(target MATCHES "^([^/]+)/")
        set(used ${CMAKE_MATCH_1})
        set(private_header TRUE)
      else()
        set(used ${module})  # beside the including file
      endif()
      if(NOT used IN_LIST allowed)
        list(APPEND problems "${file}: includes \"${target}\": `${module}` may not use `${used}` (cmake/modules.cmake)")
      elseif(private_header AND public_pos EQUAL 0)
        list(APPEND problems "${file}: a public header includes \"${target}\", a header of src/")
      elseif(private_header AND NOT used STREQUAL module AND IS_DIRECTORY ${root}/include/btcheck/${used})
        list(APPEND problems "${file}: includes \"${target}\", a private header of `${used}` (it has public ones in include/btcheck/${used})")
      endif()
    endforeach()
  endforeach()
endforeach()

if(problems)
  list(LENGTH problems count)
  string(REPLACE ";" "\n" text "${problems}")
  message(FATAL_ERROR "${count} layering problem(s):\n${text}")
endif()
list(JOIN BTCHECK_MODULES " → " order)
message(STATUS "layering: ${edges} includes agree with cmake/modules.cmake (${order})")
