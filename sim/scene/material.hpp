// An elastic material of the contact law (docs/physics.md, section 2.1). SI units.
#pragma once
#include <string>

namespace chainscope::sim {

struct Material {
  double youngs_modulus = 0.0;  // E, Pa
  double poisson_ratio = 0.0;   // nu, dimensionless, in (-1, 0.5]
  double density = 0.0;         // rho, kg/m^3

  // Shear modulus G = E / (2 (1 + nu)), Pa.
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

}  // namespace chainscope::sim
