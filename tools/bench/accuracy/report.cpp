#include "bench/accuracy/report.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace tp3::bench {
namespace {

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string segmentsLabel(int segments) { return segments == 0 ? "fixed" : std::to_string(segments); }
std::string sizeLabel(const Size& s) { return std::to_string(s.width) + "×" + std::to_string(s.height); }
const char* specularName(bool blinn) { return blinn ? "blinn" : "phong"; }
const char* spotName(bool direct) { return direct ? "direct3d" : "opengl"; }

std::vector<std::string> csvFields(const Measurement& m) {
    const BenchCase& c = m.c;
    const ErrorStats& e = m.error;
    auto ms = [](double v) { return format("%.4f", v); };
    return {modelSlug(c.model), std::to_string(c.segments), std::to_string(c.tessellation),
            lightingName(c), specularName(c.blinn), spotName(c.direct),
            std::to_string(c.size.width), std::to_string(c.size.height),
            std::to_string(uint64_t(c.size.width) * uint64_t(c.size.height)), std::to_string(m.triangles),
            std::to_string(m.fragments), std::to_string(m.frames),
            ms(m.gpuMs.median), ms(m.gpuMs.q1), ms(m.gpuMs.q3), ms(m.gpuMs.min), ms(m.gpuMs.max),
            ms(m.cpuMs.median), ms(m.cpuMs.q1), ms(m.cpuMs.q3), ms(m.cpuMs.min), ms(m.cpuMs.max),
            std::to_string(e.interiorPixels), format("%.4f", e.rmse), std::to_string(e.maxError),
            std::to_string(e.p99Error), format("%.6f", e.over3Share), std::to_string(e.silhouettePixels),
            format("%.4f", e.silhouetteRmse), format("%.6f", e.silhouetteOver3Share)};
}

std::ofstream openOut(const std::string& path) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    return out;
}

// ---------------------------------------------------------------- Markdown tables

using Filter = std::function<bool(const Measurement&)>;
using Cell = std::function<std::string(const Measurement&)>;

// One table: a row per (model, illumination), a column per value of colKey (ordered by it),
// the cell of the first measurement that passes the filter.
void pivot(std::ostream& out, const std::vector<Measurement>& rows, const Filter& keep,
           const std::function<int(const Measurement&)>& colKey,
           const std::function<std::string(int)>& colLabel, const Cell& cell) {
    std::map<int, bool> columns;
    std::map<std::pair<int, int>, std::map<int, std::string>> table;
    for (const Measurement& m : rows) {
        if (!keep(m)) continue;
        const int col = colKey(m);
        columns[col] = true;
        table[{m.c.model, lightingRank(m.c)}].emplace(col, cell(m));
    }
    if (table.empty()) {
        out << "(nothing measured)\n\n";
        return;
    }
    out << "| model | illumination |";
    for (auto& [col, _] : columns) out << ' ' << colLabel(col) << " |";
    out << "\n|---|---|";
    for (size_t i = 0; i < columns.size(); ++i) out << "---:|";
    out << '\n';
    for (auto& [key, cells] : table) {
        out << "| " << modelSlug(key.first) << " | " << lightingNameOfRank(key.second) << " |";
        for (auto& [col, _] : columns) {
            auto it = cells.find(col);
            out << ' ' << (it == cells.end() ? "" : it->second) << " |";
        }
        out << '\n';
    }
    out << '\n';
}

bool isMiddle(const Measurement& m) { return m.c.size == Size{900, 600}; }
bool defaultLights(const Measurement& m) { return !m.c.blinn && !m.c.direct; }

// The segment count closest to 32 that was measured, for the tables at one tessellation.
int pickSegments(const std::vector<Measurement>& rows) {
    int best = 0;
    for (const Measurement& m : rows)
        if (m.c.segments > 0 && (best == 0 || std::abs(m.c.segments - 32) < std::abs(best - 32))) best = m.c.segments;
    return best;
}

// The GPU time's interquartile range over its median, as a share, at each quantile of the run.
void spreadSummary(std::ostream& out, const std::vector<Measurement>& rows) {
    std::vector<double> gpu, overhead;
    for (const Measurement& m : rows) {
        if (m.gpuMs.median > 0) gpu.push_back((m.gpuMs.q3 - m.gpuMs.q1) / m.gpuMs.median);
        overhead.push_back(m.cpuMs.median - m.gpuMs.median);
    }
    if (gpu.empty()) return;
    std::sort(gpu.begin(), gpu.end());
    std::sort(overhead.begin(), overhead.end());
    out << "Timing spread: the GPU time's interquartile range is " << format("%.1f", 100 * gpu[gpu.size() / 2])
        << "% of its median for the median measurement (" << format("%.1f", 100 * gpu[gpu.size() * 9 / 10])
        << "% at the 90th percentile). CPU wall time of submit + wait exceeds the GPU time by "
        << format("%.2f", overhead[overhead.size() / 2]) << " ms (median).\n\n";
}

void writeTables(std::ostream& out, const std::vector<Measurement>& rows) {
    auto segCol = [](const Measurement& m) { return m.c.segments; };
    out << "## Error and cost against tessellation (900×600, Phong specular, OpenGL spot)\n\n"
        << "RMSE of the surface pixels off the silhouette, in 8-bit units / median GPU frame time "
           "in ms. Columns: segments (the teapot: segments/4 per patch side; the cubes: their "
           "one mesh).\n\n";
    pivot(out, rows, [](const Measurement& m) { return isMiddle(m) && defaultLights(m); }, segCol,
          segmentsLabel, [](const Measurement& m) {
              return format("%.2f", m.error.rmse) + " / " + format("%.2f", m.gpuMs.median);
          });
    out << "Share of those pixels off by more than 3/255 (%), and of the silhouette pixels in "
           "brackets:\n\n";
    pivot(out, rows, [](const Measurement& m) { return isMiddle(m) && defaultLights(m); }, segCol,
          segmentsLabel, [](const Measurement& m) {
              return format("%.1f", 100 * m.error.over3Share) + " (" +
                     format("%.0f", 100 * m.error.silhouetteOver3Share) + ")";
          });
    const int seg = pickSegments(rows);
    out << "## Specular and spot models (900×600, " << seg << " segments)\n\n"
        << "RMSE in 8-bit units; each column is its own exact reference.\n\n";
    static const char* const kLights[4] = {"phong + opengl", "blinn + opengl", "phong + direct3d",
                                           "blinn + direct3d"};
    pivot(out, rows, [seg](const Measurement& m) { return isMiddle(m) && (m.c.segments == seg || m.c.segments == 0); },
          [](const Measurement& m) { return int(m.c.blinn) + 2 * int(m.c.direct); },
          [](int k) { return std::string(kLights[k]); },
          [](const Measurement& m) { return format("%.2f", m.error.rmse); });
    out << "## Cost against resolution (" << seg << " segments, Phong specular, OpenGL spot)\n\n"
        << "Median GPU frame time in ms.\n\n";
    std::map<int, std::map<int, bool>> sizesOf;  // the models of the resolution ladder
    for (const Measurement& m : rows) sizesOf[m.c.model][m.c.size.width] = true;
    pivot(out, rows,
          [seg, &sizesOf](const Measurement& m) {
              return defaultLights(m) && (m.c.segments == seg || m.c.segments == 0) && sizesOf[m.c.model].size() > 1;
          },
          [](const Measurement& m) { return m.c.size.width; },
          [&rows](int w) {
              for (const Measurement& m : rows)
                  if (m.c.size.width == w) return sizeLabel(m.c.size);
              return std::to_string(w);
          },
          [](const Measurement& m) { return format("%.2f", m.gpuMs.median); });
    spreadSummary(out, rows);
}

void writeFullTable(std::ostream& out, const std::vector<Measurement>& rows) {
    out << "<details><summary>Every measurement (" << rows.size() << ")</summary>\n\n| ";
    for (const std::string& c : csvColumns()) out << c << " | ";
    out << "\n|";
    for (size_t i = 0; i < csvColumns().size(); ++i) out << "---|";
    out << '\n';
    for (const Measurement& m : rows) {
        out << "| ";
        for (const std::string& f : csvFields(m)) out << f << " | ";
        out << '\n';
    }
    out << "\n</details>\n";
}

}  // namespace

const std::vector<std::string>& csvColumns() {
    static const std::vector<std::string> columns = {
        "model", "segments", "tessellation", "illumination", "specular", "spot", "width", "height",
        "pixels", "triangles", "fragments", "frames",
        "gpu_ms_median", "gpu_ms_q1", "gpu_ms_q3", "gpu_ms_min", "gpu_ms_max",
        "cpu_ms_median", "cpu_ms_q1", "cpu_ms_q3", "cpu_ms_min", "cpu_ms_max",
        "interior_px", "rmse", "max_err", "p99_err", "over3_share",
        "silhouette_px", "silhouette_rmse", "silhouette_over3_share"};
    return columns;
}

void writeCsv(const std::string& path, const std::vector<Measurement>& rows) {
    std::ofstream out = openOut(path);
    const std::vector<std::string>& columns = csvColumns();
    for (size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
    out << '\n';
    for (const Measurement& m : rows) {
        const std::vector<std::string> fields = csvFields(m);
        for (size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << fields[i];
        out << '\n';
    }
}

void writeMarkdown(const std::string& path, const std::vector<Measurement>& rows, const RunInfo& info) {
    std::ofstream out = openOut(path);
    out << "# tp3-bench results\n\n"
        << "- device: " << info.device << " (" << info.cpus << " CPU threads)\n"
        << "- run: " << info.mode << "; " << info.frames << " timed frames after " << info.warmup
        << " warm-up per measurement; " << rows.size() << " measurements in "
        << format("%.0f", info.seconds) << " s\n"
        << "- date: " << info.date << "; command: `" << info.command << "`\n"
        << "- reference: analytic ray casting, except the teapot: the oracle's Phong on "
        << info.teapotReference << " segments per patch side\n\n";
    writeTables(out, rows);
    writeFullTable(out, rows);
}

}  // namespace tp3::bench
