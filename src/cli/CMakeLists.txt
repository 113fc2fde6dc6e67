# The recur executable: the command table, the option table and one file per command.
add_executable(recur main.cpp app.cpp commands.cpp options_table.cpp progress.cpp engine_options.cpp cmd_check.cpp check_folder.cpp
  scenario_common.cpp cmd_model.cpp cmd_synth.cpp synth_robust.cpp cmd_verify.cpp cmd_robustness.cpp cmd_replan.cpp
  sweep_files.cpp cmd_sweep.cpp cmd_sweep_merge.cpp cmd_report.cpp cmd_import.cpp)
target_include_directories(recur PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(recur PRIVATE recur_scenario_pipeline recur_formats recur_report recur_logic recur_model_io recur_strategy CLI11::CLI11 nlohmann_json::nlohmann_json)
