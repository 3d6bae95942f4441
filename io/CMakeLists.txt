velarium_library(velarium_io io)
target_link_libraries(velarium_io PUBLIC yaml-cpp velarium::hdf5 MPI::MPI_CXX PRIVATE nlohmann_json::nlohmann_json)
