target_sources(pdp_core PRIVATE case_schema.cpp case_toml.cpp case_writer.cpp atomic_file.cpp vtu_series.cpp
  run_table.cpp flaws_vtp.cpp)
