#pragma once
// Selection of the regularized delta function, one 1D profile applied per
// axis (the 3D kernel is the tensor product phi(rx) phi(ry) phi(rz)).
#include "ibm/kernels/cosine4.hpp"
#include "ibm/kernels/linear2.hpp"
#include "ibm/kernels/peskin4.hpp"
#include "ibm/kernels/roma3.hpp"

#include <optional>
#include <string_view>

namespace velarium::ibm {

enum class KernelType { Peskin4, Roma3, Linear2, Cosine4 };

// The names a case file uses ("peskin4", "roma3", "linear2", "cosine4").
const char* toString(KernelType k);
std::optional<KernelType> kernelFromString(std::string_view name);

class Kernel {
 public:
  explicit Kernel(KernelType type = KernelType::Peskin4) : type_(type) {}
  KernelType type() const { return type_; }
  // phi vanishes for |r| >= halfWidth().
  double halfWidth() const {
    switch (type_) {
      case KernelType::Peskin4: return 2;
      case KernelType::Roma3: return 1.5;
      case KernelType::Linear2: return 1;
      case KernelType::Cosine4: return 2;
    }
    return 2;
  }
  // Cells per axis a support can touch: ceil(2 * halfWidth).
  int points() const { return type_ == KernelType::Roma3 ? 3 : type_ == KernelType::Linear2 ? 2 : 4; }
  double operator()(double r) const {
    switch (type_) {
      case KernelType::Peskin4: return peskin4(r);
      case KernelType::Roma3: return roma3(r);
      case KernelType::Linear2: return linear2(r);
      case KernelType::Cosine4: return cosine4(r);
    }
    return 0;
  }

 private:
  KernelType type_;
};

}  // namespace velarium::ibm
