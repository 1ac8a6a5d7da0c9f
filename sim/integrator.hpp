#pragma once
// Explicit time integration of Newton's equations for every element, eqs. (6)–(8):
//   F_x = M ü_x,  F_y = M ü_y,  N = I ω̇.
// Fixed elements have inverse mass 0; non-rotating root elements inverse inertia 0, so one code path
// serves all. Each function returns the largest squared displacement since the last neighbour
// rebuild, which decides the next rebuild.
#include <cstdint>
#include <vector>

#include "sim/particles.hpp"

namespace rootdem {

struct DisplacementRef {
  const std::vector<double>* x_m;  // positions at the last neighbour rebuild
  const std::vector<double>* y_m;
  // Only elements [0, tracked) count: the soil, the only elements in the neighbour list. The root
  // keeps its own contact list and checks its own displacement (RootModel::add_forces).
  std::size_t tracked;
};

// The elements to advance: all of them, or only those listed (awake elements).
struct ElementSet {
  std::size_t count;
  const std::uint32_t* index;  // nullptr: elements 0..count-1
  int threads = 1;             // OpenMP threads sharing the loop
  std::uint32_t operator[](std::size_t k) const { return index ? index[k] : static_cast<std::uint32_t>(k); }
};

// Leapfrog (central difference): v_{n+½} = v_{n−½} + Δt·a_n, x_{n+1} = x_n + Δt·v_{n+½}.
double leapfrog_step(ParticleState& s, const ParticleProps& p, double dt_s, DisplacementRef ref,
                     ElementSet set);

// Velocity Verlet, first half: v_{n+½} = v_n + ½Δt·a_n into `half_v*`, x_{n+1} = x_n + Δt·v_{n+½},
// and the state's velocity set to the prediction v_n + Δt·a_n that the dashpots will see.
double verlet_drift(ParticleState& s, const ParticleProps& p, double dt_s, DisplacementRef ref,
                    ElementSet set, std::vector<double>& half_vx, std::vector<double>& half_vy,
                    std::vector<double>& half_w);
// Second half: v_{n+1} = v_{n+½} + ½Δt·a_{n+1}.
void verlet_kick(ParticleState& s, const ParticleProps& p, double dt_s, ElementSet set,
                 const std::vector<double>& half_vx, const std::vector<double>& half_vy,
                 const std::vector<double>& half_w);

}  // namespace rootdem
