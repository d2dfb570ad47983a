# Telemetry writers (CSV, JSON, MCAP) and plots.
coopnav_add_test(NAME test_telemetry
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_json_writer.cpp ${CMAKE_CURRENT_LIST_DIR}/test_json_reader.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_csv_writer.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_path_plot.cpp ${CMAKE_CURRENT_LIST_DIR}/test_mcap_writer.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_path_figures.cpp
  LIBS coopnav_telemetry coopnav_warnings
  LABELS unit TIMEOUT 60)
