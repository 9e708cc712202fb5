# `import twbmr`: the job reader, the simulator, the costs and identification
# as a Python module (pybind11), built into build/python/.
pybind11_add_module(twbmr_python NO_EXTRAS module.cc gain_set.cc yaml_from_python.cc)
target_link_libraries(twbmr_python PRIVATE twbmr::identify twbmr::io)
twbmr_target_defaults(twbmr_python)
set_target_properties(twbmr_python PROPERTIES OUTPUT_NAME twbmr LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
