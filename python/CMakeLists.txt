# facet._facet, the extension module of the Python package (pyproject.toml builds it through
# scikit-build-core; `-DFACET_BUILD_PYTHON=ON` builds it in a plain CMake tree).
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(_facet MODULE src/module.cpp)
target_link_libraries(_facet PRIVATE facet_core)
install(TARGETS _facet LIBRARY DESTINATION facet)
