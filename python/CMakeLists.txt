# facet._facet, the extension module of the Python package. The main build makes it (beside
# python/facet/__init__.py, in build/python/facet) from the same facet_core as the CLI and the
# tests; `pip install .` (pyproject.toml, scikit-build-core) builds it on its own, or packs the
# main build's module when given FACET_PREBUILT_MODULE (scripts/python_test.sh), so that nothing
# is compiled twice.
if(FACET_PREBUILT_MODULE)
  install(FILES ${FACET_PREBUILT_MODULE} DESTINATION facet)
  return()
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "The Python module facet._facet is not built: it needs Python's headers and pybind11 "
                  "(Debian: python3-dev pybind11-dev; scripts/setup.sh installs them)")
  return()
endif()
# NO_EXTRAS: no link-time optimization (the work is in the kernels; LTO only slows the link).
pybind11_add_module(_facet MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(_facet PRIVATE facet_core)
# The bindings at -O1 (argument conversion; the work is in facet_core): 30 CPU-s to compile at
# -O3, 21 at -O1.
target_compile_options(_facet PRIVATE $<$<CONFIG:Release>:-O1>)
set_target_properties(_facet PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/facet)
configure_file(facet/__init__.py ${CMAKE_BINARY_DIR}/python/facet/__init__.py COPYONLY)
install(TARGETS _facet LIBRARY DESTINATION facet)
