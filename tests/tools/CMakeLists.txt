# tools/figures (Python, Debian's /usr/bin/python3 with python3-matplotlib and python3-numpy).
set(MRTA_SYSTEM_PYTHON /usr/bin/python3)
add_test(NAME tools_figlib
         COMMAND ${MRTA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/figlib_test.py)
add_test(NAME tools_figures
         COMMAND ${MRTA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.py
                 --mrtasim $<TARGET_FILE:mrtasim>)
set_tests_properties(tools_figlib PROPERTIES TIMEOUT 300)
# About 80 s of CPU; generous for a machine shared with other builds.
set_tests_properties(tools_figures PROPERTIES TIMEOUT 900 COST 50)
# tools/scale_table.py: the scaling study's table, slopes and plot on a synthetic folder, and
# its `run` on a tiny two-cell study with this build's mrtasim.
add_test(NAME tools_scale_table
         COMMAND ${MRTA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scale_table_test.py
                 --mrtasim $<TARGET_FILE:mrtasim>)
set_tests_properties(tools_scale_table PROPERTIES TIMEOUT 300)
# tools/bound_ratios.py: ratios to the best plan on synthetic folders, study cells picked by axis.
add_test(NAME tools_bound_ratios
         COMMAND ${MRTA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bound_ratios_test.py)
set_tests_properties(tools_bound_ratios PROPERTIES TIMEOUT 120)
# tools/bench_csv.py: Google Benchmark JSON to CSV with every run's counters (tools/bench.sh).
add_test(NAME tools_bench_csv
         COMMAND ${MRTA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench_csv_test.py)
set_tests_properties(tools_bench_csv PROPERTIES TIMEOUT 120)
