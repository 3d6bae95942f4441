#include "app/validations.hpp"

#include "coupling/validation/validations.hpp"
#include "ibm/validation/validations.hpp"
#include "lbm/validation/validations.hpp"
#include "membrane/validation/validations.hpp"

namespace velarium::app {

std::vector<io::Validation> allValidations() {
  std::vector<io::Validation> all;
  for (auto list : {lbm::validations(), membrane::validations(), ibm::validations(), coupling::validations()})
    for (auto& v : list) all.push_back(std::move(v));
  return all;
}

}  // namespace velarium::app
