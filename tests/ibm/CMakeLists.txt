velarium_test(ibm_kernels SOURCES test_kernels.cpp LIBS velarium_ibm velarium_test_main)
velarium_test(ibm_markers SOURCES test_markers.cpp LIBS velarium_ibm velarium_test_main)
velarium_test(ibm_forcing SOURCES test_forcing.cpp LIBS velarium_ibm velarium_test_main RANKS 1 2)
