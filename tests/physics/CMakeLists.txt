mrta_add_test(test_physics SOURCES physics_test.cpp LIBS mrta_physics mrta_io)
