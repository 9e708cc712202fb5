# What a job is, without how it is read: the Job (plant, controller,
# scenarios, uncertainty, tuning, identification) and the tuning's stages.
# Header-only; io/ reads it from YAML, every library above uses it.
add_library(twbmr_job INTERFACE)
add_library(twbmr::job ALIAS twbmr_job)
target_include_directories(twbmr_job INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(twbmr_job INTERFACE twbmr::objectives)
