# `import allgrasp`: a pybind11 extension (allgrasp._core) over allgrasp_core and the pure-Python
# package around it. The build tree holds an importable package in ${CMAKE_CURRENT_BINARY_DIR}
# (the tests put it on PYTHONPATH); `cmake --install` puts it into the interpreter's site
# directory (ALLGRASP_PYTHON_INSTALL_DIR).

# Debian's interpreter, the one python3-numpy and python3-pytest serve, unless one is given
# (a python3 earlier on PATH, e.g. pyenv's, may have neither).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

# The interpreter's own site directory for local installs (where pip would put it; Debian:
# /usr/local/lib/python3.X/dist-packages), not one under CMAKE_INSTALL_PREFIX.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE site_directory OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(ALLGRASP_PYTHON_INSTALL_DIR "${site_directory}"
    CACHE PATH "where `cmake --install` puts the allgrasp Python package")

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/allgrasp)
pybind11_add_module(allgrasp_python MODULE NO_EXTRAS src/module.cpp src/hand_bindings.cpp
                    src/interruptible_search.cpp)
set_target_properties(allgrasp_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY
                                                 ${package_dir})
target_compile_options(allgrasp_python PRIVATE ${ALLGRASP_WARNINGS})
target_link_libraries(allgrasp_python PRIVATE allgrasp_core)

set(package_files __init__.py __init__.pyi _results.py py.typed)
foreach(file ${package_files})
  configure_file(allgrasp/${file} ${package_dir}/${file} COPYONLY)
endforeach()

install(TARGETS allgrasp_python LIBRARY DESTINATION ${ALLGRASP_PYTHON_INSTALL_DIR}/allgrasp)
list(TRANSFORM package_files PREPEND allgrasp/)
install(FILES ${package_files} DESTINATION ${ALLGRASP_PYTHON_INSTALL_DIR}/allgrasp)

# The pytest suite, one CTest test per file so that `ctest -j` runs them side by side. The
# leak check of python/tests/test_memory.py runs in `make test` (small searches, seconds).
file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(test_file ${test_files})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.${name} PROPERTIES
    LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};ALLGRASP_BINARY=$<TARGET_FILE:allgrasp>;ALLGRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()

# The example runs (the plot only where matplotlib is installed).
add_test(NAME python.example_ma1_grasp
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/ma1_grasp.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.example_ma1_grasp PROPERTIES
  LABELS python TIMEOUT 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
