#pragma once
// Validations of the structural solver (elements, statics, dynamics), each
// against an analytic answer. Registered in validations.cpp.
#include "io/validation.hpp"

#include <vector>

namespace velarium::membrane {

// Clamped circular membrane under uniform pressure (Hencky 1915):
// w0 = C·a·(p·a/(E·h))^(1/3), C = 0.6534 (ν = 0.3), 0.7183 (ν = 0); 1 %.
std::vector<io::CheckResult> henckyMembrane(const io::ValidationOptions& options);

// Cable under self weight against the elastic catenary (Irvine 1981).
std::vector<io::CheckResult> cableCatenary(const io::ValidationOptions& options);

// Pretensioned cable, first natural frequency f1 = (1/2L)·sqrt(T/μ).
std::vector<io::CheckResult> cableFrequency(const io::ValidationOptions& options);

// Generalized-α on an undamped 1-DOF oscillator at h/T = 0.1: period error
// and algorithmic damping against Chung & Hulbert (1993), and the order of
// accuracy from three step sizes.
std::vector<io::CheckResult> generalizedAlphaOscillator(const io::ValidationOptions& options);

}  // namespace velarium::membrane
