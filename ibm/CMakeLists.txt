velarium_library(velarium_ibm ibm)
# Eigen only for the header-only membrane::Mesh conversion (surface_from_mesh.hpp);
# ibm never links velarium_membrane.
target_link_libraries(velarium_ibm PUBLIC velarium_lbm velarium_io Eigen3::Eigen)
# No FMA contraction: a slot value w*u fused into its owner's running sum
# rounds differently from the same value sent alone across a rank boundary,
# which breaks the bitwise 1-vs-N-rank identity of the reductions.
target_compile_options(velarium_ibm PRIVATE -ffp-contract=off)
