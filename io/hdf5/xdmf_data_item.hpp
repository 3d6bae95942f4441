#pragma once
// XDMF text for the pieces every writer repeats: the number type of a C++
// type, and a DataItem that points at (a hyperslab of) an HDF5 dataset.
#include <cstdint>
#include <string>
#include <vector>

namespace velarium::io {

template <class T>
std::string xdmfNumberType();  // `NumberType="Float" Precision="8"` etc.

// "a b c" for Dimensions="...".
std::string xdmfDimensions(const std::vector<std::uint64_t>& dims);

// <DataItem Format="HDF">file.h5:/name</DataItem> for the whole dataset.
std::string xdmfDataset(const std::string& numberType, const std::vector<std::uint64_t>& dims,
                        const std::string& h5file, const std::string& dataset, const std::string& indent);

// A HyperSlab DataItem selecting rows [row, row+1) of dataset `dims`: one
// block's (or one frame's) part of a global array.
std::string xdmfRowSlab(const std::string& numberType, const std::vector<std::uint64_t>& dims, std::uint64_t row,
                        const std::string& h5file, const std::string& dataset, const std::string& indent);

}  // namespace velarium::io
