#include "solid/constitutive/LinearElastic.hpp"

namespace op {
namespace {
const bool registered = ConstitutiveModelRegistry::add<LinearElastic>("linearElastic");
}
}  // namespace op
