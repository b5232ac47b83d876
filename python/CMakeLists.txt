# The Python wing: `import feudalnav` over the C++ core (pybind11). The module is built into
# build/python/feudalnav/ beside its pure-Python part, so `PYTHONPATH=build/python python3` finds
# it; `cmake --install` puts it in the prefix's dist-packages.
find_package(Python3 COMPONENTS Interpreter Development.Module Development.Embed REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
# Actors written in Python (`type: python:module.Class`): one OBJECT library (its registration is a
# static initialiser) in both the feudalnav command, which embeds an interpreter, and the module.
add_library(feudalnav_python_actors OBJECT src/python_actor.cpp)
target_link_libraries(feudalnav_python_actors PUBLIC feudalnav_framework pybind11::headers Python3::Module)
set_target_properties(feudalnav_python_actors PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(TARGET feudalnav)
  target_link_libraries(feudalnav PRIVATE feudalnav_python_actors Python3::Python)
endif()
# NO_EXTRAS: no link-time optimisation (a serial LTO step per build), no stripping.
pybind11_add_module(feudalnav_python MODULE NO_EXTRAS src/module.cpp)
set_target_properties(feudalnav_python PROPERTIES OUTPUT_NAME _feudalnav
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/feudalnav)
# Every actor type a graph may name: the simulator's, the agent's, the framework's examples.
target_link_libraries(feudalnav_python PRIVATE feudalnav_framework feudalnav_example_actors feudalnav_actors feudalnav_eval
                      feudalnav_python_actors)
# The pure-Python part, copied beside the module at build time.
file(GLOB FEUDALNAV_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/feudalnav/*.py)
foreach(py ${FEUDALNAV_PYTHON_FILES})
  get_filename_component(name ${py} NAME)
  configure_file(${py} ${CMAKE_BINARY_DIR}/python/feudalnav/${name} COPYONLY)
endforeach()
set(FEUDALNAV_PYTHON_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/feudalnav)
install(TARGETS feudalnav_python LIBRARY DESTINATION ${FEUDALNAV_PYTHON_DIR})
install(FILES ${FEUDALNAV_PYTHON_FILES} DESTINATION ${FEUDALNAV_PYTHON_DIR})
