#include "io/hdf5/xdmf_data_item.hpp"

namespace velarium::io {

template <>
std::string xdmfNumberType<double>() { return "NumberType=\"Float\" Precision=\"8\""; }
template <>
std::string xdmfNumberType<float>() { return "NumberType=\"Float\" Precision=\"4\""; }
template <>
std::string xdmfNumberType<std::uint8_t>() { return "NumberType=\"UChar\" Precision=\"1\""; }
template <>
std::string xdmfNumberType<std::int64_t>() { return "NumberType=\"Int\" Precision=\"8\""; }

std::string xdmfDimensions(const std::vector<std::uint64_t>& dims) {
  std::string out;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    if (i) out += ' ';
    out += std::to_string(dims[i]);
  }
  return out;
}

std::string xdmfDataset(const std::string& numberType, const std::vector<std::uint64_t>& dims,
                        const std::string& h5file, const std::string& dataset, const std::string& indent) {
  return indent + "<DataItem Format=\"HDF\" " + numberType + " Dimensions=\"" + xdmfDimensions(dims) + "\">" +
         h5file + ":/" + dataset + "</DataItem>\n";
}

std::string xdmfRowSlab(const std::string& numberType, const std::vector<std::uint64_t>& dims, std::uint64_t row,
                        const std::string& h5file, const std::string& dataset, const std::string& indent) {
  // Start, stride and count, one row each, over all dimensions.
  std::vector<std::uint64_t> start(dims.size(), 0), stride(dims.size(), 1), count = dims;
  start[0] = row;
  count[0] = 1;
  std::string out = indent + "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" + xdmfDimensions(count) +
                    "\" Type=\"HyperSlab\">\n";
  out += indent + "  <DataItem Dimensions=\"3 " + std::to_string(dims.size()) + "\" Format=\"XML\">" +
         xdmfDimensions(start) + " " + xdmfDimensions(stride) + " " + xdmfDimensions(count) + "</DataItem>\n";
  out += xdmfDataset(numberType, dims, h5file, dataset, indent + "  ");
  out += indent + "</DataItem>\n";
  return out;
}

}  // namespace velarium::io
