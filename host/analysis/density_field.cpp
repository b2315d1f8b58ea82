#include "host/analysis/density_field.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace cohdem {

double Mesh::mean() const {
  return coverage.empty() ? 0.0 : std::accumulate(coverage.begin(), coverage.end(), 0.0) / coverage.size();
}

Mesh indicator_mesh(const SystemState& st, const MeshSettings& s) {
  if (s.cells_per_a <= 0 || s.supersampling < 1) throw std::invalid_argument("mesh: resolution must be positive");
  Mesh m;
  const double l[2] = {st.cell.length[0], st.cell.length[1]};
  m.nx = std::max(1, int(std::ceil(l[0] * s.cells_per_a / s.a)));
  m.ny = std::max(1, int(std::ceil(l[1] * s.cells_per_a / s.a)));
  m.hx = l[0] / m.nx;
  m.hy = l[1] / m.ny;
  m.coverage.assign(std::size_t(m.nx) * m.ny, 0.0);
  const int q = s.supersampling;
  const double weight = 1.0 / (q * q);
  const auto& p = st.particles;
  for (int k = 0; k < p.size(); ++k) {
    const double x = p.sx[k] * l[0], y = p.sy[k] * l[1], r = 0.5 * p.diameter[k], r2 = r * r;
    for (int iy = int(std::floor((y - r) / m.hy)); iy <= int(std::floor((y + r) / m.hy)); ++iy) {
      for (int ix = int(std::floor((x - r) / m.hx)); ix <= int(std::floor((x + r) / m.hx)); ++ix) {
        int inside = 0;
        for (int a = 0; a < q; ++a) {
          const double py = (iy + (a + 0.5) / q) * m.hy - y;
          for (int b = 0; b < q; ++b) {
            const double px = (ix + (b + 0.5) / q) * m.hx - x;
            inside += px * px + py * py < r2;
          }
        }
        if (inside == 0) continue;
        const int cx = ((ix % m.nx) + m.nx) % m.nx, cy = ((iy % m.ny) + m.ny) % m.ny;
        m.coverage[std::size_t(cy) * m.nx + cx] += inside * weight;
      }
    }
  }
  for (double& c : m.coverage) c = std::min(c, 1.0);  // contacts overlap by ~1e-5 a
  return m;
}

ScatteringFunction scattering_function(const Mesh& m) {
  const int nx = m.nx, ny = m.ny, hx_modes = nx / 2 + 1;
  const double lx = nx * m.hx, ly = ny * m.hy, area = lx * ly, cell = m.hx * m.hy;
  double* in = fftw_alloc_real(std::size_t(nx) * ny);
  fftw_complex* out = fftw_alloc_complex(std::size_t(hx_modes) * ny);
  fftw_plan plan = fftw_plan_dft_r2c_2d(ny, nx, in, out, FFTW_ESTIMATE);
  std::copy(m.coverage.begin(), m.coverage.end(), in);
  fftw_execute(plan);
  const double dk = 2 * M_PI / std::max(lx, ly);
  const double k_max = std::min(M_PI / m.hx, M_PI / m.hy);
  const int shells = int(k_max / dk + 0.5) + 1;
  std::vector<double> sum_k(shells, 0.0), sum_i(shells, 0.0), weight(shells, 0.0);
  ScatteringFunction s;
  for (int my = 0; my < ny; ++my) {
    const double ky = 2 * M_PI * (my <= ny / 2 ? my : my - ny) / ly;
    for (int mx = 0; mx < hx_modes; ++mx) {
      const double kx = 2 * M_PI * mx / lx;
      const fftw_complex& c = out[std::size_t(my) * hx_modes + mx];
      const double intensity = (c[0] * c[0] + c[1] * c[1]) * cell * cell / area;
      // The half plane stands for its mirror image too (a real field: chi(-k) = chi(k)*).
      const double w = (mx == 0 || (nx % 2 == 0 && mx == nx / 2)) ? 1.0 : 2.0;
      s.sum_all_modes += w * intensity;
      const double k = std::hypot(kx, ky);
      const int shell = int(k / dk + 0.5);
      if (k == 0 || k > k_max || shell >= shells) continue;
      sum_k[shell] += w * k;
      sum_i[shell] += w * intensity;
      weight[shell] += w;
    }
  }
  for (int b = 1; b < shells; ++b) {
    if (weight[b] == 0) continue;
    s.k.push_back(sum_k[b] / weight[b]);
    s.intensity.push_back(sum_i[b] / weight[b]);
  }
  fftw_destroy_plan(plan);
  fftw_free(in);
  fftw_free(out);
  return s;
}

PowerLawFit fit_power_law(const ScatteringFunction& s, double a) {
  PowerLawFit f;
  const double k_top = M_PI / a;
  int peak = -1;
  for (std::size_t b = 0; b < s.k.size() && s.k[b] < k_top; ++b)
    if (peak < 0 || s.intensity[b] > s.intensity[peak]) peak = int(b);
  if (peak < 0) return f;
  // The plateau reaches as far as I stays within 80% of its top.
  int edge = peak;
  while (edge + 1 < int(s.k.size()) && s.k[edge + 1] < k_top && s.intensity[edge + 1] >= 0.8 * s.intensity[peak])
    ++edge;
  f.k_lo = 1.5 * s.k[edge];
  f.k_hi = k_top;
  std::vector<double> x, y;
  for (std::size_t b = 0; b < s.k.size(); ++b) {
    if (s.k[b] < f.k_lo || s.k[b] > f.k_hi || s.intensity[b] <= 0) continue;
    x.push_back(std::log(s.k[b]));
    y.push_back(std::log(s.intensity[b]));
  }
  const int n = int(x.size());
  if (n < 4) return f;
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0, sxy = 0;
  for (int i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  const double slope = sxy / sxx, intercept = my - slope * mx;
  double rss = 0;
  for (int i = 0; i < n; ++i) rss += std::pow(y[i] - intercept - slope * x[i], 2);
  f.d_f = -slope;
  f.d_f_error = std::sqrt(rss / (n - 2) / sxx);
  f.prefactor = std::exp(intercept);
  // Crossover: prefactor k_c^-d_F = plateau, pivoting about the centroid of the fitted points.
  const double plateau = std::log(s.intensity[peak]);
  const auto xi_for = [&](double d) { return 2 * M_PI / std::exp(mx + (my - plateau) / d); };
  f.xi = xi_for(f.d_f);
  f.xi_error = 0.5 * std::abs(xi_for(f.d_f + f.d_f_error) - xi_for(f.d_f - f.d_f_error));
  return f;
}

Pores find_pores(const Mesh& m) {
  Pores p;
  const int nx = m.nx, ny = m.ny;
  const std::size_t cells = std::size_t(nx) * ny;
  std::vector<int> label(cells, -1);
  std::vector<long> ux(cells), uy(cells);  // unwrapped coordinates, in cells, within a pore
  std::vector<std::size_t> queue;
  double weighted = 0, total = 0;
  for (std::size_t seed = 0; seed < cells; ++seed) {
    if (m.coverage[seed] >= 0.5 || label[seed] >= 0) continue;
    const int id = p.count++;
    bool wraps = false;
    double n = 0, sx = 0, sy = 0, sxx = 0;
    label[seed] = id;
    ux[seed] = long(seed % nx);
    uy[seed] = long(seed / nx);
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t c = queue[head];
      const double x = ux[c] * m.hx, y = uy[c] * m.hy;
      n += 1;
      sx += x;
      sy += y;
      sxx += x * x + y * y;
      const int cx = int(c % nx), cy = int(c / nx);
      const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& d : steps) {
        const std::size_t e = std::size_t((cy + d[1] + ny) % ny) * nx + (cx + d[0] + nx) % nx;
        if (m.coverage[e] >= 0.5) continue;
        const long ex = ux[c] + d[0], ey = uy[c] + d[1];
        if (label[e] < 0) {
          label[e] = id;
          ux[e] = ex;
          uy[e] = ey;
          queue.push_back(e);
        } else if (ux[e] != ex || uy[e] != ey) {
          wraps = true;  // reached again as another periodic image: the pore spans the cell
        }
      }
    }
    if (wraps) {
      ++p.percolating;
      continue;
    }
    const double area = n * m.hx * m.hy;
    const double rg = std::sqrt(std::max(0.0, sxx / n - (sx / n) * (sx / n) - (sy / n) * (sy / n)));
    weighted += area * rg;
    total += area;
  }
  if (total > 0) p.xi_prime = weighted / total;
  return p;
}

DensityCorrelation density_correlation(const SystemState& st, const MeshSettings& s) {
  DensityCorrelation d;
  const Mesh m = indicator_mesh(st, s);
  d.nx = m.nx;
  d.ny = m.ny;
  d.phi_mesh = m.mean();
  d.scattering = scattering_function(m);
  d.fit = fit_power_law(d.scattering, s.a);
  d.pores = find_pores(m);
  return d;
}

}  // namespace cohdem
