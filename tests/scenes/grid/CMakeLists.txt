zsn_test(NAME floor_grid_test SOURCES floor_grid_test.cc DEPS zsn::scenes::grid)
