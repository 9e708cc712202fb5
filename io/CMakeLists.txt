# Files in and out: jobs (YAML), gain sets, logs and run CSVs, atomic writes.
add_library(twbmr_io yaml_reader.cc job_keys.cc folder_lock.cc job_reader.cc tuning_reader.cc identify_reader.cc yaml_writer.cc gain_file.cc plant_file.cc gain_export.cc deployed_controller.cc code_text.cc c_controller.cc
  file_hash.cc atomic_file.cc run_csv.cc log_csv.cc csv_columns.cc log_units.cc uncertainty_reader.cc identification_file.cc claims_file.cc compare_file.cc figures_file.cc job_selection.cc job_template.cc)
add_library(twbmr::io ALIAS twbmr_io)
target_link_libraries(twbmr_io PUBLIC twbmr::job twbmr::objectives twbmr::base ${TWBMR_YAML_TARGET} PRIVATE fmt::fmt)
target_include_directories(twbmr_io SYSTEM PRIVATE ${TWBMR_FCCP_INCLUDE})
twbmr_target_defaults(twbmr_io)
