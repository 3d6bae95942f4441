velarium_test(membrane_mesh_generators SOURCES test_generators.cpp test_disc_annulus.cpp
  LIBS velarium_membrane velarium_test_main)
velarium_test(membrane_mesh_gmsh SOURCES test_gmsh.cpp LIBS velarium_membrane velarium_test_main)
velarium_test(membrane_mesh_planform SOURCES test_planform.cpp LIBS velarium_membrane velarium_test_main)
velarium_test(membrane_formfinding SOURCES test_urs_kernels.cpp test_form_finder.cpp test_catenoid.cpp
  LIBS velarium_membrane velarium_test_main)
# The quick checks run with every build; the mesh-convergence study (the
# `--full` validation) is the same binary filtered, labelled long.
set_tests_properties(membrane_formfinding PROPERTIES
  ENVIRONMENT "${VELARIUM_TEST_ENV};GTEST_FILTER=-CatenoidLong.*")
add_test(NAME membrane_formfinding_convergence COMMAND membrane_formfinding --gtest_filter=CatenoidLong.*)
set_tests_properties(membrane_formfinding_convergence PROPERTIES LABELS "long;mpi1" TIMEOUT 600
  ENVIRONMENT "${VELARIUM_TEST_ENV}")
velarium_test(membrane_formfinding_file SOURCES test_form_file.cpp LIBS velarium_membrane velarium_test_main
  RANKS 1 2)
