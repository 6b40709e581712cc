mrta_add_test(test_scenarios SOURCES scenario_test.cpp LIBS mrta_app mrta_planning)
