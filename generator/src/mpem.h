// Multipole Electromagnet Model (MPEM) calibrations (Petruska et al., IEEE Trans. Magn. 2017): the format of
// ../shared/calibration/mpem/README.md read with every defect located in the calibration file, and the
// generator's treatment of a fit's artefacts (negligible sources against the workspace).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace magmpc::gen {

/// One source of a coil (or of the offset field): ψ = Σ_n (A_n rⁿ + B_n r^-(n+1)) P_n(d·r̂), n = 1..order.
struct MultipoleSource {
    int coil = 0;                        ///< index in Coil_List order; the coil count for the offset field
    std::string name;                    ///< "Coil_2/Src_1", for messages and the manifest
    std::array<double, 3> position{};    ///< m
    std::array<double, 3> direction{};   ///< unit
    std::vector<double> a, b;            ///< A_n, B_n for n = 1..size (zero where the file has none)
    int line = 0;                        ///< of Source_Position in the file (messages)
    int column = 0;
};

/// A source the generator leaves out, and why (listed in the manifest).
struct DroppedSource {
    MultipoleSource source;
    double distance;    ///< from the workspace, m
    double bound;       ///< largest field it makes beyond the keep-out distance, T/A
    double threshold;   ///< the fraction of its coil's field at the centre it stays below, T/A
};

struct MpemCalibration {
    std::string file;                    ///< as given
    std::string system;                  ///< System_Name
    std::array<double, 3> ws_min{}, ws_max{};  ///< Workspace_Dimensions, m
    std::vector<std::string> coils;      ///< Coil_List without the offset entry
    bool has_offset = false;
    std::vector<MultipoleSource> sources;     ///< kept (after select_sources)
    std::vector<DroppedSource> dropped;
    std::vector<std::array<double, 3>> keep_out;  ///< sources within the keep-out distance of the workspace
    int order = 1;                       ///< the highest n over all sources
    bool has_a = false;
    std::string text;                    ///< the file's bytes (hashed into the generated code's stamp)
};

/// Reads an MPEM file. Every defect is a yaml::Error at its node in that file (FILE:LINE:COL): a coil listed and
/// missing, a coil present and not listed, a source without or with both coefficient lists, a zero direction,
/// a workspace that is not three [min, max] pairs with min < max.
MpemCalibration read_mpem(const std::string& path);

/// The artefact rule: a source is dropped when, everywhere in the workspace at least `kMpemKeepOut` from it, its
/// field is below `kMpemNegligible` × its coil's field magnitude at the workspace centre; a source within
/// `kMpemKeepOut` of the workspace, dropped or kept, makes the ball of that radius around it refused by the mapping
/// (its own term dominates there: the model means nothing). A source inside the workspace is an error at its
/// position.
inline constexpr double kMpemKeepOut = 1e-3;     // m
inline constexpr double kMpemNegligible = 1e-5;  // of the coil's centre field: the float32 agreement target
void select_sources(MpemCalibration& cal, const std::array<double, 3>& ws_min, const std::array<double, 3>& ws_max);

/// Distance from p to the box [lo, hi] (0 inside), m.
double box_distance(const std::array<double, 3>& p, const std::array<double, 3>& lo, const std::array<double, 3>& hi);

/// Field (T/A) and gradient ∂b_i/∂x_j (T/(m·A)) of one source at p, analytic, in double precision.
void multipole_field(const MultipoleSource& s, const std::array<double, 3>& p, std::array<double, 3>& b,
                     std::array<std::array<double, 3>, 3>& g);

}  // namespace magmpc::gen
