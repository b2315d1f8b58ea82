#pragma once
// Density correlations of a state (MODEL.md section 7): the indicator field of the disks on a
// regular periodic mesh, its FFT (FFTW), the scattering function I(k) = |chi_hat(k)|^2 / A
// averaged over shells of |k|, the power law k^-d_F and the correlation length xi, and the pores
// (connected void regions) with their mass-averaged radius of gyration xi'.
#include <cmath>
#include <vector>

#include "host/state/system_state.hpp"

namespace cohdem {

struct MeshSettings {
  double cells_per_a = 8;  // mesh resolution: cells per largest diameter a
  int supersampling = 4;   // s x s points per cell: each cell holds its covered fraction
  double a = 1;            // largest diameter
};

struct Mesh {
  int nx = 0, ny = 0;
  double hx = 1, hy = 1;         // cell sizes
  std::vector<double> coverage;  // covered fraction of each cell, row-major (y * nx + x)
  double mean() const;           // the mesh's solid fraction
};

Mesh indicator_mesh(const SystemState& state, const MeshSettings& settings);

struct ScatteringFunction {
  std::vector<double> k, intensity;  // shell means (k > 0), shells 2 pi / max(L) wide
  double sum_all_modes = 0;          // sum of I over every wave vector, k = 0 included (Parseval)
};

ScatteringFunction scattering_function(const Mesh& mesh);

struct PowerLawFit {
  double d_f = NAN, d_f_error = NAN;  // I ~ prefactor k^-d_F over [k_lo, k_hi]
  double prefactor = NAN, k_lo = NAN, k_hi = NAN;
  double xi = NAN, xi_error = NAN;  // 2 pi / k_c, k_c where the power law meets the plateau
};

// The plateau: the largest I at k < pi / a, and the shells after it within 80% of it, up to
// k_plateau. The power law is fitted (least squares in log-log) over [1.5 k_plateau, pi / a]
// when that holds at least 4 shells; xi = 2 pi / k_c where it meets the plateau's top.
PowerLawFit fit_power_law(const ScatteringFunction& s, double a);

struct Pores {
  int count = 0, percolating = 0;  // void regions; those wrapping around the periodic cell
  double xi_prime = NAN;           // sum(area Rg) / sum(area) over the non-percolating ones
};

// Void: cells with coverage below one half; connected through their edges, across the boundary.
Pores find_pores(const Mesh& mesh);

struct DensityCorrelation {
  int nx = 0, ny = 0;
  double phi_mesh = 0;
  ScatteringFunction scattering;
  PowerLawFit fit;
  Pores pores;
};

DensityCorrelation density_correlation(const SystemState& state, const MeshSettings& settings);

}  // namespace cohdem
