zsn_test(NAME house_mesh_test SOURCES house_mesh_test.cc DEPS zsn::scenes::mesh)
zsn_test(NAME scene_file_test SOURCES scene_file_test.cc DEPS zsn::scenes::mesh zsn::scenes::procgen zsn::scenes::furnish)
zsn_test(NAME furniture_models_test SOURCES furniture_models_test.cc DEPS zsn::scenes::mesh zsn::scenes::procgen zsn::scenes::furnish)
