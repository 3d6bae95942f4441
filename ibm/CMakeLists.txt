velarium_library(velarium_ibm ibm)
# Eigen only for the header-only membrane::Mesh conversion (surface_from_mesh.hpp);
# ibm never links velarium_membrane.
target_link_libraries(velarium_ibm PUBLIC velarium_lbm velarium_io Eigen3::Eigen)
