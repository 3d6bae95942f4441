velarium_library(velarium_lbm lbm)
target_link_libraries(velarium_lbm PUBLIC velarium_io MPI::MPI_CXX OpenMP::OpenMP_CXX OpenVDB::openvdb velarium::fftw3)
