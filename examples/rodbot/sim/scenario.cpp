#include "scenario.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <magmpc/yaml.h>

namespace rodbot {

namespace {

using magmpc::yaml::Reader;

void parse_path(const Reader& r, const YAML::Node& n, PathSpec& p) {
    r.check_keys(n, "path", {"type", "a", "b", "radius", "center", "speed", "omega_fraction"});
    p.type = r.choice(r.required(n, "type", "path"), "path.type", {"limacon", "circle"});
    p.a = r.positive(n, "a", "path", p.a);
    p.b = r.positive(n, "b", "path", p.b);
    p.radius = r.positive(n, "radius", "path", p.radius);
    p.speed = r.positive(n, "speed", "path", p.speed);
    p.omega_fraction = r.positive(n, "omega_fraction", "path", p.omega_fraction);
    if (n["center"]) {
        const auto c = r.numbers(n["center"], "path.center", 2);
        p.center[0] = c[0];
        p.center[1] = c[1];
    }
    if (p.speed > 1.0) r.fail(n["speed"], "'path.speed' is above the RodBot's 1 mm/s");
}

void parse_detour(const Reader& r, const YAML::Node& n, DetourSpec& d) {
    r.expect_map(n, "detour");
    r.check_keys(n, "detour", {"enabled", "margin", "speed_max", "omega_max", "omega_min", "step", "lead", "lag", "smoothing"});
    d.enabled = n["enabled"] ? r.boolean(n["enabled"], "detour.enabled") : true;
    d.margin = r.non_negative(n, "margin", "detour", d.margin);
    d.speed_max = r.positive(n, "speed_max", "detour", d.speed_max);
    if (d.speed_max > kRodbotVMax) r.fail(n["speed_max"], "'detour.speed_max' is above the RodBot's 1 mm/s");
    d.omega_max = r.positive(n, "omega_max", "detour", d.omega_max);
    if (d.omega_max > kRodbotOmegaMax) r.fail(n["omega_max"], "'detour.omega_max' is above the RodBot's π/8 rad/s");
    d.omega_min = n["omega_min"] ? r.number(n["omega_min"], "detour.omega_min") : -d.omega_max;
    if (d.omega_min < -kRodbotOmegaMax || d.omega_min >= d.omega_max)
        r.fail(n["omega_min"] ? n["omega_min"] : n, "'detour.omega_min' must lie in [−π/8, detour.omega_max)");
    d.step = r.positive(n, "step", "detour", d.step);
    const double ticks = d.step / 0.01;
    if (std::abs(ticks - std::round(ticks)) > 1e-9) r.fail(n["step"], "'detour.step' must be a multiple of the reference's 0.01 s");
    d.lead = r.non_negative(n, "lead", "detour", d.lead);
    d.lag = r.non_negative(n, "lag", "detour", d.lag);
    d.smoothing = r.non_negative(n, "smoothing", "detour", d.smoothing);
}

}  // namespace

Scenario load_scenario(const std::string& file) {
    const magmpc::yaml::Document doc = magmpc::yaml::load(file);
    const YAML::Node& root = doc.root;
    const Reader r(file);
    r.check_keys(root, "", {"name", "solver", "duration", "replan_rate", "path", "initial_offset", "obstacles",
                            "obstacles_at", "detour", "robot_radius", "plant", "controller", "vision", "tracker", "coils", "transient"});
    Scenario s;
    s.file = file;
    s.name = r.text(r.required(root, "name", ""), "name");
    if (root["solver"]) s.solver = r.choice(root["solver"], "solver", {"rodbot_mpc", "rodbot_mpc_fast", "rodbot_mpc_fast_rate"});
    s.duration = r.positive(root, "duration", "", s.duration);
    s.replan_rate = r.positive(root, "replan_rate", "", s.replan_rate);
    if (s.replan_rate > 30) r.fail(root["replan_rate"], "'replan_rate' above the 30 Hz vision rate");
    parse_path(r, r.required(root, "path", ""), s.path);
    if (root["initial_offset"]) {
        const auto v = r.numbers(root["initial_offset"], "initial_offset", 3);
        for (int i = 0; i < 3; ++i) s.initial_offset[i] = v[static_cast<std::size_t>(i)];
    }
    if (const YAML::Node obs = root["obstacles"]) {
        if (!obs.IsSequence()) r.fail(obs, "'obstacles' must be a list");
        for (std::size_t i = 0; i < obs.size(); ++i) {
            const std::string path = "obstacles[" + std::to_string(i) + "]";
            r.check_keys(obs[i], path, {"center", "radius", "appear_at", "velocity", "stop_at", "walk"});
            const auto c = r.numbers(r.required(obs[i], "center", path), path + ".center", 2);
            Obstacle o{c[0], c[1], r.number(r.required(obs[i], "radius", path), path + ".radius")};
            if (!(o.radius > 0)) r.fail(obs[i]["radius"], "'" + path + ".radius' must be positive");
            o.appear_at = r.non_negative(obs[i], "appear_at", path, o.appear_at);
            if (obs[i]["velocity"]) {
                const auto v = r.numbers(obs[i]["velocity"], path + ".velocity", 2);
                o.vx = v[0];
                o.vy = v[1];
                if (std::hypot(o.vx, o.vy) > kRodbotVMax)
                    r.fail(obs[i]["velocity"], "'" + path + ".velocity' is faster than the RodBot's 1 mm/s: it could not keep clear");
            }
            if (obs[i]["stop_at"]) {
                o.stop_at = r.number(obs[i]["stop_at"], path + ".stop_at");
                if (!(o.stop_at >= o.appear_at)) r.fail(obs[i]["stop_at"], "'" + path + ".stop_at' must not be before its appear_at");
            }
            o.walk = r.non_negative(obs[i], "walk", path, o.walk);
            s.obstacles.push_back(o);
        }
    }
    if (root["obstacles_at"])
        s.obstacles_at_prediction = r.choice(root["obstacles_at"], "obstacles_at", {"reference", "prediction"}) == "prediction";
    if (root["detour"]) parse_detour(r, root["detour"], s.detour);
    s.robot_radius = r.positive(root, "robot_radius", "", s.robot_radius);
    if (const YAML::Node p = root["plant"]) {
        r.check_keys(p, "plant", {"slip", "perimeter", "step_out_frequency", "step_out_field", "field", "heading_lag",
                                  "frequency_margin", "heading_walk", "slip_patch", "slip_patch_size",
                                  "slip_patch_period", "step_out_scale"});
        s.plant.slip = r.positive(p, "slip", "plant", s.plant.slip);
        s.plant.perimeter = r.positive(p, "perimeter", "plant", s.plant.perimeter);
        s.plant.step_out_frequency = r.positive(p, "step_out_frequency", "plant", s.plant.step_out_frequency);
        s.plant.step_out_field = r.positive(p, "step_out_field", "plant", s.plant.step_out_field);
        s.plant.field = r.positive(p, "field", "plant", s.plant.field);
        s.plant.heading_lag = r.non_negative(p, "heading_lag", "plant", s.plant.heading_lag);
        s.plant.frequency_margin = r.positive(p, "frequency_margin", "plant", s.plant.frequency_margin);
        s.plant.heading_walk = r.non_negative(p, "heading_walk", "plant", s.plant.heading_walk);
        s.plant.slip_patch = r.non_negative(p, "slip_patch", "plant", s.plant.slip_patch);
        if (s.plant.slip_patch >= 1) r.fail(p["slip_patch"], "'plant.slip_patch' must be below 1 (η stays positive)");
        s.plant.slip_patch_size = r.positive(p, "slip_patch_size", "plant", s.plant.slip_patch_size);
        s.plant.slip_patch_period = r.positive(p, "slip_patch_period", "plant", s.plant.slip_patch_period);
        s.plant.step_out_scale = r.positive(p, "step_out_scale", "plant", s.plant.step_out_scale);
    }
    if (const YAML::Node c = root["controller"]) {
        r.check_keys(c, "controller", {"slip", "estimate_slip", "compensate_latency"});
        s.controller_slip = r.positive(c, "slip", "controller", s.controller_slip);
        if (c["estimate_slip"]) s.estimate_slip = r.boolean(c["estimate_slip"], "controller.estimate_slip");
        if (c["compensate_latency"]) s.compensate_latency = r.boolean(c["compensate_latency"], "controller.compensate_latency");
    }
    if (const YAML::Node v = root["vision"]) {
        r.check_keys(v, "vision", {"rate", "position_noise", "heading_noise", "latency", "drop_rate", "outlier_rate",
                                   "outlier_position", "outlier_heading"});
        s.vision.rate = r.positive(v, "rate", "vision", s.vision.rate);
        s.vision.position_noise = r.non_negative(v, "position_noise", "vision", s.vision.position_noise);
        s.vision.heading_noise = r.non_negative(v, "heading_noise", "vision", s.vision.heading_noise);
        s.vision.latency = r.non_negative(v, "latency", "vision", s.vision.latency);
        s.vision.drop_rate = r.non_negative(v, "drop_rate", "vision", s.vision.drop_rate);
        s.vision.outlier_rate = r.non_negative(v, "outlier_rate", "vision", s.vision.outlier_rate);
        if (s.vision.drop_rate >= 1) r.fail(v["drop_rate"], "'vision.drop_rate' must be below 1");
        if (s.vision.outlier_rate >= 1) r.fail(v["outlier_rate"], "'vision.outlier_rate' must be below 1");
        s.vision.outlier_position = r.non_negative(v, "outlier_position", "vision", s.vision.outlier_position);
        s.vision.outlier_heading = r.non_negative(v, "outlier_heading", "vision", s.vision.outlier_heading);
    }
    if (const YAML::Node t = root["tracker"]) {
        r.check_keys(t, "tracker", {"position_noise", "drop_rate", "position_walk", "velocity_walk", "sigmas", "growth_max"});
        s.tracker.position_noise = r.positive(t, "position_noise", "tracker", s.tracker.position_noise);
        s.tracker.drop_rate = r.non_negative(t, "drop_rate", "tracker", s.tracker.drop_rate);
        if (s.tracker.drop_rate >= 1) r.fail(t["drop_rate"], "'tracker.drop_rate' must be below 1");
        s.tracker.position_walk = r.non_negative(t, "position_walk", "tracker", s.tracker.position_walk);
        s.tracker.velocity_walk = r.non_negative(t, "velocity_walk", "tracker", s.tracker.velocity_walk);
        s.tracker.sigmas = r.non_negative(t, "sigmas", "tracker", s.tracker.sigmas);
        s.tracker.growth_max = r.non_negative(t, "growth_max", "tracker", s.tracker.growth_max);
    }
    if (root["coils"]) s.coils = r.boolean(root["coils"], "coils");
    s.transient = r.non_negative(root, "transient", "", s.transient);
    return s;
}

Scenario simple_plant(Scenario s) {
    s.plant.heading_walk = s.plant.slip_patch = 0;
    s.plant.step_out_scale = 1;
    s.vision.drop_rate = s.vision.outlier_rate = 0;
    s.tracker.drop_rate = 0;
    return s;
}

Scenario ideal(Scenario s) {
    s = simple_plant(s);
    s.vision.position_noise = s.vision.heading_noise = s.vision.latency = 0;
    s.tracker.position_noise = 0;
    s.plant.slip = s.controller_slip;
    s.plant.heading_lag = 0;
    return s;
}

}  // namespace rodbot
