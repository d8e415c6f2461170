cgrasp_add_test(test_apps SOURCES test_svg_cli.cpp LIBS)
