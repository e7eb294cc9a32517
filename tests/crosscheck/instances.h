// Instance families of the cross-check harness. Each family is a list of sequences; a sequence is solved
// in order with warm start (closed loop), different sequences start cold.
#pragma once

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "host_qp_model.h"

namespace magmpc::crosscheck {

struct Sequence {
    std::string family;
    std::string name;
    std::vector<Instance> steps;
};

/// The closed loop of shared/BENCHMARK.md: circle of radius 2 mm at 0.5 mm/s, 40 steps from the initial
/// deviation (0.1, −0.1, 0.05), obstacle (1.5, −1.5) r 0.2 when the spec allows one. The plant is driven by
/// `exact_command` (the reference solver's first input for each QP), so the sequence does not depend on the
/// solver being checked.
Sequence benchmark_sequence(const ProblemSpec& spec, const std::function<Pose(const Instance&)>& exact_command);

/// The paper's settings: a limaçon loop (Fig. 5) and a circle with an obstacle (Fig. 7), open-loop samples
/// along the path with perturbed states.
std::vector<Sequence> paper_sequences(const ProblemSpec& spec, std::mt19937& rng, int steps);

/// Random smooth references in the workspace, random deviations (some large enough to saturate), and
/// 0..max obstacles near the path. Each case is its own (cold) sequence.
std::vector<Sequence> random_instances(const ProblemSpec& spec, std::mt19937& rng, int count);

/// v_r = 0, straight lines, an obstacle centred on the reference, one far away, the robot inside one.
std::vector<Sequence> degenerate_instances(const ProblemSpec& spec, std::mt19937& rng, int count);

/// Exact unicycle step of BENCHMARK.md's sequence E (second order in T, as the model's discretisation).
Pose plant_step(const Pose& x, double v, double omega, double T);

/// The exact arc of constant v, ω over T (sequence H's plant).
Pose plant_arc(const Pose& x, double v, double omega, double T);

/// Sequence H of shared/BENCHMARK.md: the square with a too-fast side, two obstacles, the backwards start, `steps`
/// steps (H: 60; HF, at T_s = 0.1 s: 600, the same 60 s); the plant moves by `exact_command` (the reference
/// solver's first input) along an exact arc.
Sequence hard_sequence(const ProblemSpec& spec, const std::function<Pose(const Instance&)>& exact_command, int steps = 60);

/// Sequence H's reference at time t.
Pose hard_reference(double t);

/// The speed along sequence H's reference at time t (its side's: sequence L's velocity reference).
double hard_reference_speed(double t);

/// Instances at the edges of the constraints: obstacles grazing the way, references along the workspace's
/// edge, saturating deviations, references spinning faster than ω allows. Each its own cold sequence.
std::vector<Sequence> edge_instances(const ProblemSpec& spec, std::mt19937& rng, int count);

/// With rate terms: a command in force, uniform within the input bounds (and the turning cone), for every
/// instance that has none (the sequences carry their previous command from the second step on).
void add_previous_inputs(const ProblemSpec& spec, std::mt19937& rng, std::vector<Sequence>& sequences);

}  // namespace magmpc::crosscheck
