zsn_test(NAME recipe_test SOURCES recipe_test.cc DEPS zsn::scenes::dataset)
zsn_test(NAME batch_import_test SOURCES batch_import_test.cc DEPS zsn::scenes::dataset)
target_compile_definitions(recipe_test PRIVATE ZSN_SOURCE_ROOT="${ZSN_SOURCE_ROOT}")
