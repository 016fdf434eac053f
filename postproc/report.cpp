#include "report.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "fit.h"
#include "heatmap.h"
#include "paper_table.h"
#include "svg.h"

using nlohmann::json;

namespace fitcorr {

json json_number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

namespace {

json value_err(double v, double e) {
  return {{"value", json_number(v)}, {"err", json_number(e)}};
}
json triple(const double *v) {
  return json::array({json_number(v[0]), json_number(v[1]), json_number(v[2])});
}

std::string fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}
std::string fmt_err(double v, double e, int digits = 3) {
  return fmt(v, digits) + (std::isfinite(e) ? " ± " + fmt(e, digits) : "");
}

}  // namespace

json fit_json(const std::string &file, const chutecorr::RunAnalysis &a) {
  json j;
  j["file"] = file;
  j["theta"] = json_number(a.theta);
  j["h"] = json_number(a.h_nominal);
  j["h_effective"] = json_number(a.h_effective);
  j["z_layer"] = json_number(a.z_layer);
  j["blocks"] = a.blocks;
  j["mean"] = a.time_mean ? "time" : "instant";
  j["bootstrap_block"] = a.bootstrap_block;
  j["bootstrap_block_resolved"] = a.bootstrap_block_resolved;
  j["samples"] = a.samples;
  j["phi_bulk"] = value_err(a.phi_bulk, a.phi_bulk_err);
  j["vx"] = value_err(a.vx, a.vx_err);
  j["gammadot"] = value_err(a.gammadot, a.gammadot_err);
  j["I"] = value_err(a.inertial, a.inertial_err);
  j["I_bulk"] = value_err(a.inertial_bulk, a.inertial_bulk_err);
  j["u2"] = {{"value", triple(a.u2)}, {"err", triple(a.u2_err)}};
  j["u2_inst"] = {{"value", triple(a.u2_inst)}, {"err", triple(a.u2_inst_err)}};
  j["epsilon"] = a.epsilon;
  j["lambda_yy"] = value_err(a.lambda_yy_eps, a.lambda_yy_eps_err);
  j["lambda_yy_extrapolated"] = a.lambda_yy_extrapolated;
  j["r"] = a.r;
  j["lags"] = json::array();
  for (const auto &l : a.lags) {
    json lj;
    lj["lag_steps"] = l.lag_steps;
    lj["lag_tau"] = l.lag_tau;
    lj["strain"] = json_number(l.strain);
    lj["samples"] = l.samples;
    lj["n_layer"] = l.n_layer;
    lj["vbar"] = triple(l.vbar);
    lj["u2"] = triple(l.u2);
    lj["sigma2"] = triple(l.sigma2);
    // Appendix A: the velocity PDFs' shape (Gaussian: kurtosis 3, 0.0027 beyond 3 sigma)
    const double kurt[3] = {l.pdf[0].kurtosis, l.pdf[1].kurtosis, l.pdf[2].kurtosis};
    const double far[3] = {l.pdf[0].beyond_3, l.pdf[1].beyond_3, l.pdf[2].beyond_3};
    lj["pdf_kurtosis"] = triple(kurt);
    lj["pdf_beyond_3sigma"] = triple(far);
    lj["components"] = json::array();
    for (const auto &c : l.comps) {
      json cj;
      cj["name"] = c.name;
      cj["lambda"] = value_err(c.lambda, c.lambda_err);
      cj["L"] = value_err(c.length_L, c.length_L_err);
      cj["c0"] = json_number(c.c.empty() ? NAN : c.c[0]);
      cj["c0_fit_ratio"] = json_number(c.c0_fit);
      cj["residual"] = json_number(c.residual);
      // Pouliquen's L over lambda (2.66 = ln(1/0.07) for an exponential), and what an exponential
      // with the fit's own intercept would give: the difference is C(r)'s tail beyond the fit
      // window (docs/validation.md, "L against lambda")
      cj["L_over_lambda"] = json_number(c.length_L / c.lambda);
      cj["L_over_lambda_exponential"] = json_number(std::log(c.c0_fit / a.decay_fraction));
      cj["points"] = c.points;
      json cs = json::array();
      for (double v : c.c) cs.push_back(json_number(v));
      cj["c"] = cs;
      lj["components"].push_back(cj);
    }
    j["lags"].push_back(lj);
  }
  json p;
  auto arr = [](const std::vector<double> &v) {
    json o = json::array();
    for (double x : v) o.push_back(json_number(x));
    return o;
  };
  p["z"] = arr(a.profile.z);
  p["phi"] = arr(a.profile.phi);
  p["vx"] = arr(a.profile.vx);
  p["temperature"] = arr(a.profile.temperature);
  p["I"] = arr(a.profile.inertial);
  j["profile"] = p;
  j["warnings"] = a.warnings;
  return j;
}

std::string fit_text(const std::string &file, const chutecorr::RunAnalysis &a) {
  std::ostringstream o;
  o << "run file " << file << ": " << a.blocks << " blocks, " << a.samples << " samples";
  if (a.time_mean) o << "; u relative to the layer's time-averaged mean (--mean time)";
  if (a.bootstrap_block > 0)
    o << "; error bars: bootstrap of runs of " << a.bootstrap_block << " block"
      << (a.bootstrap_block > 1 ? "s" : "");
  o << "\n";
  o << "theta " << fmt(a.theta, 1) << "  z_layer " << fmt(a.z_layer, 2) << "  phi_bulk "
    << fmt_err(a.phi_bulk, a.phi_bulk_err) << "  <v_x> " << fmt_err(a.vx, a.vx_err, 2) << "\n";
  o << "gdot tau0 " << fmt_err(a.gammadot, a.gammadot_err) << "  I "
    << fmt_err(a.inertial, a.inertial_err) << "  I(P/rho_bulk) "
    << fmt_err(a.inertial_bulk, a.inertial_bulk_err) << "\n";
  o << "<(u^inst)^2> " << fmt(a.u2_inst[0]) << " " << fmt(a.u2_inst[1]) << " " << fmt(a.u2_inst[2])
    << "  <u^2> (smallest lag) " << fmt(a.u2[0]) << " " << fmt(a.u2[1]) << " "
    << fmt(a.u2[2])
    // the run file's moments are those of the instantaneous mean, whatever --mean says
    << (a.time_mean ? "  (both: the instantaneous mean subtracted, as in Table I)" : "") << "\n";
  o << "lambda_yy at eps = " << a.epsilon << ": " << fmt_err(a.lambda_yy_eps, a.lambda_yy_eps_err)
    << (a.lambda_yy_extrapolated ? " (extrapolated)" : "") << "\n";
  if (!a.lags.empty() && std::isfinite(a.lags[0].pdf[1].kurtosis)) {
    const auto &p = a.lags[0].pdf;
    o << "velocity PDFs (smallest lag): kurtosis " << fmt(p[0].kurtosis, 2) << " "
      << fmt(p[1].kurtosis, 2) << " " << fmt(p[2].kurtosis, 2) << " (Gaussian 3), beyond 3 sigma "
      << fmt(p[0].beyond_3, 4) << " " << fmt(p[1].beyond_3, 4) << " " << fmt(p[2].beyond_3, 4)
      << " (Gaussian 0.0027)\n";
  }
  o << "\n";
  o << "| lag (tau) | strain |";
  if (!a.lags.empty())
    for (const auto &c : a.lags[0].comps) o << " lambda_" << c.name << " |";
  o << "\n|---|---|";
  if (!a.lags.empty())
    for (size_t i = 0; i < a.lags[0].comps.size(); ++i) o << "---|";
  o << "\n";
  for (const auto &l : a.lags) {
    o << "| " << fmt(l.lag_tau, 4) << " | " << fmt(l.strain) << " |";
    for (const auto &c : l.comps) o << " " << fmt_err(c.lambda, c.lambda_err) << " |";
    o << "\n";
  }
  for (const auto &w : a.warnings) o << "warning: " << w << "\n";
  return o.str();
}

const std::vector<TableRow> &table_rows() {
  static const std::vector<TableRow> rows = {
      {"theta", "theta (deg)", "$\\theta$", [](auto &a) { return std::make_pair(a.theta, NAN); },
       1},
      {"h", "h/d", "$h/d$", [](auto &a) { return std::make_pair(a.h_nominal, NAN); }, 1},
      {"phi_bulk", "phi_bulk", "$\\phi_\\textrm{bulk}$",
       [](auto &a) { return std::make_pair(a.phi_bulk, a.phi_bulk_err); }, 3},
      {"z_layer", "z_layer/d", "$z_\\textrm{layer}/d$",
       [](auto &a) { return std::make_pair(a.z_layer, NAN); }, 1},
      {"vx", "<v_x>", "$\\langle v_x\\rangle$",
       [](auto &a) { return std::make_pair(a.vx, a.vx_err); }, 2},
      {"gammadot", "gdot tau0", "$\\dot\\gamma\\tau_0$",
       [](auto &a) { return std::make_pair(a.gammadot, a.gammadot_err); }, 3},
      {"I", "I", "$I$", [](auto &a) { return std::make_pair(a.inertial, a.inertial_err); }, 3},
      {"I_bulk", "I (P/rho_bulk)", "$I_\\textrm{bulk}$",
       [](auto &a) { return std::make_pair(a.inertial_bulk, a.inertial_bulk_err); }, 3},
      {"u2ix", "<(u_x^inst)^2>", "$\\langle (u_x^{inst})^2\\rangle$",
       [](auto &a) { return std::make_pair(a.u2_inst[0], a.u2_inst_err[0]); }, 3},
      {"u2iy", "<(u_y^inst)^2>", "$\\langle (u_y^{inst})^2\\rangle$",
       [](auto &a) { return std::make_pair(a.u2_inst[1], a.u2_inst_err[1]); }, 3},
      {"u2iz", "<(u_z^inst)^2>", "$\\langle (u_z^{inst})^2\\rangle$",
       [](auto &a) { return std::make_pair(a.u2_inst[2], a.u2_inst_err[2]); }, 3},
      {"u2x", "<u_x^2> (smallest lag)", "$\\langle u_x^2\\rangle_{\\Delta t_1}$",
       [](auto &a) { return std::make_pair(a.u2[0], a.u2_err[0]); }, 3},
      {"u2y", "<u_y^2> (smallest lag)", "$\\langle u_y^2\\rangle_{\\Delta t_1}$",
       [](auto &a) { return std::make_pair(a.u2[1], a.u2_err[1]); }, 3},
      {"u2z", "<u_z^2> (smallest lag)", "$\\langle u_z^2\\rangle_{\\Delta t_1}$",
       [](auto &a) { return std::make_pair(a.u2[2], a.u2_err[2]); }, 3},
      {"lambda_yy", "lambda_yy(eps)/d", "$\\lambda_{yy}^{\\epsilon}/d$",
       [](auto &a) { return std::make_pair(a.lambda_yy_eps, a.lambda_yy_eps_err); }, 2},
  };
  return rows;
}

std::string table(const std::vector<std::string> &files,
                  const std::vector<chutecorr::RunAnalysis> &runs, const std::string &format) {
  using Row = TableRow;
  const std::vector<Row> &rows = table_rows();
  std::ostringstream o;
  if (format == "json") {
    json j = json::array();
    for (size_t i = 0; i < runs.size(); ++i) {
      const auto &a = runs[i];
      j.push_back({{"file", files[i]},
                   {"theta", json_number(a.theta)},
                   {"h", json_number(a.h_nominal)},
                   {"z_layer", json_number(a.z_layer)},
                   {"phi_bulk", json_number(a.phi_bulk)},
                   {"phi_bulk_err", json_number(a.phi_bulk_err)},
                   {"vx", json_number(a.vx)},
                   {"vx_err", json_number(a.vx_err)},
                   {"gammadot", json_number(a.gammadot)},
                   {"gammadot_err", json_number(a.gammadot_err)},
                   {"I", json_number(a.inertial)},
                   {"I_err", json_number(a.inertial_err)},
                   {"I_bulk", json_number(a.inertial_bulk)},
                   {"I_bulk_err", json_number(a.inertial_bulk_err)},
                   {"u2", triple(a.u2)},
                   {"u2_err", triple(a.u2_err)},
                   {"u2_inst", triple(a.u2_inst)},
                   {"u2_inst_err", triple(a.u2_inst_err)},
                   {"epsilon", a.epsilon},
                   {"lambda_yy", json_number(a.lambda_yy_eps)},
                   {"lambda_yy_err", json_number(a.lambda_yy_eps_err)}});
    }
    return j.dump(2) + "\n";
  }
  if (format == "csv") {
    o << "quantity";
    for (const auto &f : files) o << "," << f;
    o << "\n";
    for (const Row &r : rows) {
      o << r.key;
      for (const auto &a : runs) o << "," << fmt(r.get(a).first, r.digits + 1);
      o << "\n";
      if (r.key != "theta" && r.key != "h" && r.key != "z_layer") {
        o << r.key << "_err";
        for (const auto &a : runs) o << "," << fmt(r.get(a).second, r.digits + 1);
        o << "\n";
      }
    }
    return o.str();
  }
  if (format == "tex") {
    o << "\\begin{tabular}{|c||";
    for (size_t i = 0; i < runs.size(); ++i) o << "c|";
    o << "}\n";
    for (const Row &r : rows) {
      o << r.tex;
      for (const auto &a : runs) {
        auto [v, e] = r.get(a);
        o << " & $" << fmt(v, r.digits) << (std::isfinite(e) ? "\\pm" + fmt(e, r.digits) : "")
          << "$";
      }
      o << " \\\\ \\hline\n";
    }
    o << "\\end{tabular}\n";
    return o.str();
  }
  if (format != "md")
    throw std::invalid_argument("unknown table format '" + format + "' (md, csv, tex, json)");
  o << "| quantity |";
  for (const auto &f : files) o << " " << f << " |";
  o << "\n|---|";
  for (size_t i = 0; i < files.size(); ++i) o << "---|";
  o << "\n";
  for (const Row &r : rows) {
    o << "| " << r.label << " |";
    for (const auto &a : runs) {
      auto [v, e] = r.get(a);
      o << " " << fmt_err(v, e, r.digits) << " |";
    }
    o << "\n";
  }
  return o.str();
}

// lambda_yy with its error bars against dt and against strain, one point per lag.
std::pair<Series, Series> lambda_yy_series(const chutecorr::RunAnalysis &a,
                                           const std::string &label) {
  Series st{label, {}, {}}, se{label, {}, {}};
  for (const auto &l : a.lags)
    for (const auto &c : l.comps)
      if (c.name == "yy") {
        for (Series *s : {&st, &se}) {
          s->y.push_back(c.lambda);
          s->err.push_back(c.lambda_err);
        }
        st.x.push_back(l.lag_tau);
        se.x.push_back(l.strain);
      }
  return {st, se};
}

namespace {
// A figure (Plot or HeatMap) and the numbers it draws, DIR/NAME.svg and DIR/NAME.csv (each
// written whole or not at all: text_file.h).
template <class Figure>
void save_figure(const Figure &p, const std::string &dir, const std::string &name,
                 std::vector<std::string> &written) {
  const std::string base = dir + "/" + name.substr(0, name.size() - 4);  // name ends in .svg
  p.save(base + ".svg");
  written.push_back(base + ".svg");
  p.save_csv(base + ".csv");
  written.push_back(base + ".csv");
}
}  // namespace

std::vector<std::string> plot(const chutecorr::RunAnalysis &a, const std::string &dir) {
  std::vector<std::string> written;
  auto save = [&](const Plot &p, const std::string &name) { save_figure(p, dir, name, written); };
  // the paper's value where a figure shows a Table I number of this run's column
  const PaperColumn *paper = paper_column(a.theta, a.h_nominal);
  auto mark = [&](Plot &p, double x, double y) {
    if (paper) p.references.push_back({"paper (Table I)", x, y});
  };
  std::string run = "theta " + fmt(a.theta, 1) + ", z_layer " + fmt(a.z_layer, 1) +
                    (a.time_mean ? ", time-averaged mean" : "");
  // Fig. 5 (surf): normalised C_ab(r), log scale, with the fitted exponentials
  for (size_t l = 0; l < a.lags.size(); ++l) {
    const auto &lag = a.lags[l];
    Plot p;
    p.title = "C_ab(r)/C_ab(0), dt = " + fmt(lag.lag_tau, 3) +
              " tau0 (eps = " + fmt(lag.strain, 3) + "), " + run;
    p.xlabel = "r / d";
    p.ylabel = "C(r) / C(0) (dimensionless)";
    p.log_y = true;
    for (size_t ci = 0; ci < lag.comps.size(); ++ci) {
      const auto &c = lag.comps[ci];
      Series s{"C_" + c.name + " (lambda " + fmt(c.lambda, 2) + ")",
               a.r,
               {},
               false,
               true,
               false,
               static_cast<int>(ci)};
      for (double v : c.c) s.y.push_back(c.c.empty() || !(c.c[0] > 0) ? NAN : v / c.c[0]);
      p.series.push_back(s);
      if (std::isfinite(c.lambda)) {
        Series f{"fit", {}, {}, true, false, true, static_cast<int>(ci), false};
        // 101 points to the fit's reach (a counted loop: r += r_max / 100 never ended at r_max 0)
        const double reach = std::min(a.r.back(), 4 * c.lambda);
        for (int k = 0; k <= 100 && k * a.r.back() / 100 <= reach; ++k) {
          const double r = k * a.r.back() / 100;
          f.x.push_back(r);
          f.y.push_back(c.c0_fit * std::exp(-r / c.lambda));
          if (!(a.r.back() > 0)) break;
        }
        p.series.push_back(f);
      }
    }
    save(p, "corr_lag" + std::to_string(l) + ".svg");
  }
  // Figs. 8 (lyy_surf) and 10 (lyy_epsilon)
  Plot pt{"lambda_yy against dt, " + run, "dt / tau0", "lambda_yy / d", false, {}};
  Plot pe{"lambda_yy against strain, " + run,
          "strain eps = gdot dt (dimensionless)",
          "lambda_yy / d",
          false,
          {}};
  Plot ps{"sigma^2_a = <u_a^2>/(gdot d)^2, " + run,
          "strain eps (dimensionless)",
          "sigma^2 (dimensionless)",
          true,
          {}};
  if (paper) mark(pe, 0.1, paper->lambda_yy);
  auto [st, se] = lambda_yy_series(a, "lambda_yy");
  Series sig[3] = {{"sigma^2_x", {}, {}}, {"sigma^2_y", {}, {}}, {"sigma^2_z", {}, {}}};
  for (const auto &l : a.lags) {
    for (int k = 0; k < 3; ++k) {
      sig[k].x.push_back(l.strain);
      sig[k].y.push_back(l.sigma2[k]);
    }
  }
  pt.log_x = pe.log_x = ps.log_x = true;
  pt.series.push_back(st);
  pe.series.push_back(se);
  for (auto &s : sig) ps.series.push_back(s);
  save(pt, "lambda_yy_vs_dt.svg");
  save(pe, "lambda_yy_vs_strain.svg");
  save(ps, "sigma2_vs_strain.svg");
  // velocity PDFs (inset of Fig. 12 (cyy0_epsilon))
  if (!a.lags.empty() && !a.lags[0].hist_centres.empty()) {
    Plot pp{"PDF of u_y / sqrt(<u_y^2>), " + run,
            "u_y / sqrt(<u_y^2>) (dimensionless)",
            "probability density (dimensionless)",
            true,
            {}};
    for (const auto &l : a.lags)
      pp.series.push_back({"dt = " + fmt(l.lag_tau, 3), l.hist_centres, l.hist[1]});
    Series gauss{"Gaussian", {}, {}, true, false, true};
    for (double x : a.lags[0].hist_centres) {
      gauss.x.push_back(x);
      gauss.y.push_back(std::exp(-x * x / 2) / std::sqrt(2 * M_PI));
    }
    pp.series.push_back(gauss);
    save(pp, "velocity_pdf.svg");
  }
  if (!a.profile.z.empty()) {
    Plot phi{"volume fraction phi(z), " + run,
             "z / d",
             "phi (dimensionless)",
             false,
             {{"phi", a.profile.z, a.profile.phi}}};
    Plot vx{"velocity v_x(z), " + run,
            "z / d",
            "v_x / sqrt(g d)",
            false,
            {{"v_x", a.profile.z, a.profile.vx}}};
    Plot inertial{"inertial number I(z) (P / rho_g), " + run,
                  "z / d",
                  "I (dimensionless)",
                  false,
                  {{"I", a.profile.z, a.profile.inertial}}};
    if (paper) {
      mark(phi, paper->z_layer, paper->phi_bulk);
      mark(vx, paper->z_layer, paper->vx);
      // Table I's I is I_bulk (P / (phi rho_g)): drawn on this P / rho_g curve as I_bulk /
      // sqrt(phi)
      mark(inertial, paper->z_layer, paper->inertial / std::sqrt(paper->phi_bulk));
    }
    save(phi, "profile_phi.svg");
    save(vx, "profile_vx.svg");
    save(inertial, "profile_I.svg");
  }
  // the 2-D maps C_b(dx, dy) / C_b(0, 0), one per lag and velocity component (Sec. II.B, Eq. (8)
  // with a separation vector)
  for (size_t l = 0; l < a.lags.size(); ++l)
    for (int b = 0; b < 3; ++b) {
      const auto &lag = a.lags[l];
      if (lag.map[b].empty()) continue;
      const char *xyz = "xyz";
      HeatMap h{"C_" + std::string(1, xyz[b]) + "(dx, dy)/C(0), dt = " + fmt(lag.lag_tau, 3) +
                    " tau0 (eps = " + fmt(lag.strain, 3) + "), " + run,
                "dx / d (downslope)",
                "dy / d",
                "C(dx, dy) / C(0, 0)",
                lag.map_x,
                lag.map_y,
                lag.map[b]};
      save_figure(h, dir, "map_lag" + std::to_string(l) + "_" + xyz[b] + ".svg", written);
    }
  return written;
}

std::vector<std::string> plot_compare(const std::vector<std::string> &files,
                                      const std::vector<chutecorr::RunAnalysis> &runs,
                                      const std::string &dir) {
  // Figs. 8 (lyy_surf) and 10 (lyy_epsilon): lambda_yy of several runs on one set of axes
  Plot pt{"lambda_yy against dt", "dt / tau0", "lambda_yy / d", false, {}, true};
  Plot pe{"lambda_yy against strain",
          "strain eps = gdot dt (dimensionless)",
          "lambda_yy / d",
          false,
          {},
          true};
  for (size_t k = 0; k < runs.size(); ++k) {
    const auto &a = runs[k];
    auto [st, se] = lambda_yy_series(a, "theta " + fmt(a.theta, 1) + ", z " + fmt(a.z_layer, 1));
    if (st.x.empty()) throw std::runtime_error(files[k] + " holds no yy component");
    pt.series.push_back(st);
    pe.series.push_back(se);
    if (const PaperColumn *paper = paper_column(a.theta, a.h_nominal))
      pe.references.push_back({"paper " + fmt(a.theta, 1) + " deg", 0.1, paper->lambda_yy});
  }
  std::vector<std::string> written;
  save_figure(pt, dir, "compare_lambda_yy_vs_dt.svg", written);
  save_figure(pe, dir, "compare_lambda_yy_vs_strain.svg", written);
  return written;
}

}  // namespace fitcorr
