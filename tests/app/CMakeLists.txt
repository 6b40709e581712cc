mrta_add_test(test_app SOURCES cli_test.cpp movingai_cli_test.cpp cli_terminal_test.cpp compare_cli_test.cpp compare_stats_test.cpp run_summary_test.cpp progress_heartbeat_test.cpp solve_command_test.cpp progress_tty_test.cpp interrupt_test.cpp interrupt_mid_round_test.cpp registry_docs_test.cpp registry_names_test.cpp rendering_off_test.cpp run_manifest_test.cpp cbba_liveness_test.cpp budget_blocked_test.cpp work_pool_test.cpp parallel_bidding_test.cpp LIBS mrta_app mrta_allocation mrta_planning mrta_render)
# forkpty (the terminal progress test) lives in libutil.
target_link_libraries(test_app PRIVATE util)
add_dependencies(test_app mrtasim)
# Whole simulations run three times each: the longest tests of the module.
mrta_add_test(test_shared_fields COST 50 SOURCES shared_fields_test.cpp LIBS mrta_app mrta_allocation mrta_planning)
mrta_add_test(test_bound_cli SOURCES bound_cli_test.cpp LIBS mrta_app)
add_dependencies(test_bound_cli mrtasim)
