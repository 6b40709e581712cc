mrta_add_test(test_behaviour COST 30 SOURCES behaviour_identity_test.cpp)
add_dependencies(test_behaviour mrtasim)
