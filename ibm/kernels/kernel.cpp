#include "ibm/kernels/kernel.hpp"

namespace velarium::ibm {

const char* toString(KernelType k) {
  switch (k) {
    case KernelType::Peskin4: return "peskin4";
    case KernelType::Roma3: return "roma3";
    case KernelType::Linear2: return "linear2";
    case KernelType::Cosine4: return "cosine4";
  }
  return "?";
}

std::optional<KernelType> kernelFromString(std::string_view name) {
  for (KernelType k : {KernelType::Peskin4, KernelType::Roma3, KernelType::Linear2, KernelType::Cosine4})
    if (name == toString(k)) return k;
  return std::nullopt;
}

}  // namespace velarium::ibm
