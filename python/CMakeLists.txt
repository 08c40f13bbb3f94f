# The Python module laneplan (pybind11): target laneplan_python, file _laneplan.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (the module only wraps calls into the
# library, and an LTO link of it takes half a minute on 2 cores) and no strip.
pybind11_add_module(laneplan_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/map_bindings.cpp
  src/planner_bindings.cpp
  src/io_bindings.cpp
)
set_target_properties(laneplan_python PROPERTIES OUTPUT_NAME _laneplan
                                                 LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(laneplan_python PRIVATE laneplan::laneplan)
laneplan_warnings(laneplan_python)
