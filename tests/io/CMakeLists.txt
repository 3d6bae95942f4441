velarium_test(io_case SOURCES test_case_schema.cpp test_case_lists.cpp test_markdown_reference.cpp
  LIBS velarium_io velarium_test_main)
