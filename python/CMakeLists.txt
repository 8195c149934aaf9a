# The `swarm3d` Python package: swarm3d/_core (pybind11) beside swarm3d/__init__.py, in
# ${CMAKE_CURRENT_BINARY_DIR} (PYTHONPATH=build/<type>/python) and installed by `cmake --install`.
pybind11_add_module(swarm3d_python MODULE NO_EXTRAS
  module.cpp
  bind_run.cpp
  bind_world.cpp
  bind_lattice.cpp
)
target_link_libraries(swarm3d_python PRIVATE swarm3d::scenarios swarm3d::lattice
  swarm3d::controllers_base)
set(SWARM3D_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/swarm3d)
set_target_properties(swarm3d_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SWARM3D_PYTHON_PACKAGE_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# the package's Python files, copied beside the module whenever they change
set(SWARM3D_PYTHON_FILES swarm3d/__init__.py)
set(SWARM3D_PYTHON_COPIES)
foreach(file IN LISTS SWARM3D_PYTHON_FILES)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${file}
            ${CMAKE_CURRENT_BINARY_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  list(APPEND SWARM3D_PYTHON_COPIES ${CMAKE_CURRENT_BINARY_DIR}/${file})
endforeach()
add_custom_target(swarm3d_python_files ALL DEPENDS ${SWARM3D_PYTHON_COPIES})
add_dependencies(swarm3d_python swarm3d_python_files)

# Debian's interpreter looks in /usr/local/lib/python3.X/dist-packages for a /usr/local prefix
set(SWARM3D_PYTHON_INSTALL_DIR
  "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where `cmake --install` puts the swarm3d package (relative to the prefix)")
install(TARGETS swarm3d_python LIBRARY DESTINATION ${SWARM3D_PYTHON_INSTALL_DIR}/swarm3d)
install(FILES ${SWARM3D_PYTHON_FILES} DESTINATION ${SWARM3D_PYTHON_INSTALL_DIR}/swarm3d)
if(SWARM3D_SANITIZE)
  # glue code heavy in templates: unoptimized in the sanitizer build (still instrumented)
  target_compile_options(swarm3d_python PRIVATE -O0)
endif()
