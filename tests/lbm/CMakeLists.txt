# Each registered lbm validation backs one test that asserts all its checks.
set(_libs velarium_lbm velarium_test_main)
velarium_test(lbm_poiseuille SOURCES test_poiseuille.cpp LIBS ${_libs} TIMEOUT 300)
velarium_test(lbm_taylor_green SOURCES test_taylor_green.cpp LIBS ${_libs} TIMEOUT 300)
velarium_test(lbm_channel_inlet_outlet SOURCES test_channel_inlet_outlet.cpp LIBS ${_libs} TIMEOUT 300)
velarium_test(lbm_cavity_ghia SOURCES test_cavity_ghia.cpp LIBS ${_libs} TIMEOUT 300)
velarium_test(lbm_parallel_identity SOURCES test_parallel_identity.cpp LIBS ${_libs} RANKS 1 2 TIMEOUT 300)
velarium_test(lbm_conservation SOURCES test_conservation.cpp LIBS ${_libs} TIMEOUT 300)
velarium_test(lbm_validation_full SOURCES test_validation_full.cpp LIBS ${_libs} RANKS 2 LABELS long TIMEOUT 3600)
