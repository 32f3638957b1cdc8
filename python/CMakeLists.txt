# The Python module `btcheck` (docs/python.md): a package folder in the build tree,
# <build>/python/btcheck/, holding the compiled extension `_btcheck` and links to the package's
# Python files here, so that editing them needs no rebuild. tools/install-python.sh puts
# <build>/python on an interpreter's path.
set(BTCHECK_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/btcheck)
file(MAKE_DIRECTORY ${BTCHECK_PYTHON_PACKAGE})
file(GLOB BTCHECK_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/btcheck/*.py)
foreach(file IN LISTS BTCHECK_PYTHON_FILES)
  get_filename_component(name ${file} NAME)
  if(NOT EXISTS ${BTCHECK_PYTHON_PACKAGE}/${name})
    file(CREATE_LINK ${file} ${BTCHECK_PYTHON_PACKAGE}/${name} SYMBOLIC)
  endif()
endforeach()

file(GLOB BTCHECK_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: the project decides link-time optimisation (BTCHECK_LTO), not pybind11.
pybind11_add_module(_btcheck MODULE NO_EXTRAS ${BTCHECK_BINDING_SOURCES})
target_compile_options(_btcheck PRIVATE ${BTCHECK_WARNINGS})
target_link_libraries(_btcheck PRIVATE btcheck_lib)
set_target_properties(_btcheck PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BTCHECK_PYTHON_PACKAGE})

if(BTCHECK_BUILD_TESTS)
  # The pytest suite (python/tests), one ctest entry; pytest prints its own count with -V.
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BTCHECK_BINARY=$<TARGET_FILE:btcheck>;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 900)
endif()
