#include "dcmstress/campaign/campaign_toml.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string_view>

#include "dcmstress/campaign/campaign_document.hpp"
#include "dcmstress/campaign/episode_record.hpp"
#include "dcmstress/campaign/push_columns.hpp"
#include "dcmstress/episode/episode_tables.hpp"
#include "dcmstress/episode/episode_toml.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/text_file.hpp"
#include "parameter_toml.hpp"
#include "table_plot_toml.hpp"

namespace dcmstress::campaign {
namespace {

constexpr Range kStep{0, 10000, "(step index)", false, true};
constexpr Range kOffset{0.0, 10.0, "s"};
constexpr Range kFraction{0.0, 0.999, "(fraction of the phase)"};
constexpr Range kDirection{-360.0, 720.0, "deg"};
constexpr Range kImpulse{0.0, 1e4, "N s", true};
constexpr Range kDeltaV{0.0, 10.0, "m/s", true};
constexpr Range kDcmOffset{0.0, 5.0, "m", true};
constexpr Range kDuration{0.0, 5.0, "s", true};
constexpr double kMaxEpisodes = 1e8;

Parameter make_parameter(std::string prefix, const char* key, ParameterTarget target, bool swing,
                         ParameterSource source) {
  Parameter p;
  p.name = prefix + "." + key;
  p.target = target;
  p.swing = swing;
  p.source = std::move(source);
  return p;
}

Range unit_range(PushUnit unit) {
  switch (unit) {
    case PushUnit::Impulse: return kImpulse;
    case PushUnit::DeltaV: return kDeltaV;
    case PushUnit::DcmOffset: return kDcmOffset;
  }
  return kImpulse;
}

/// The one of impulse, delta_v and dcm_offset that [push] gives.
PushUnit read_push_unit(const io::StrictTomlTable& t) {
  std::optional<PushUnit> given;
  for (PushUnit unit : kPushUnits) {
    if (!t.has(to_string(unit))) continue;
    if (given)
      t.error(std::string(to_string(unit)), "give the push's size once, in one of impulse [N s], delta_v [m/s] "
                                            "and dcm_offset [m] (this [push] also gives " +
                                                std::string(to_string(*given)) + ")");
    given = unit;
  }
  if (!given) t.error("impulse", "missing: give the push's size as impulse [N s], delta_v [m/s] or dcm_offset [m]");
  return *given;
}

/// The parameters of [push] or [swing_disturbance], in column order (no
/// impulse for max-push, which searches it); the push's size in `unit`.
void read_perturbation(io::StrictTomlTable& t, bool swing, CampaignCommand command, PushUnit unit,
                       std::vector<Parameter>& out) {
  const std::string prefix = swing ? "swing" : "push";
  out.push_back(make_parameter(prefix, "step", ParameterTarget::Step, swing, read_source(t, "step", kStep)));
  if (!swing) {
    std::vector<double> phases{0.0};
    if (t.has("phase")) {
      const std::vector<std::string> names = t.type("phase") == toml::node_type::array
                                                 ? t.strings("phase", 1)
                                                 : std::vector<std::string>{t.string("phase")};
      phases.clear();
      for (const std::string& name : names)
        phases.push_back(episode::parse_support(name, t.where("phase")) == dcm::Support::Single ? 0.0 : 1.0);
    }
    Parameter phase = make_parameter(prefix, "phase", ParameterTarget::Phase, swing, phases);
    phase.labels = {"SS", "DS"};  // indexed by the value
    out.push_back(std::move(phase));
  }
  if (t.has("offset") && t.has("fraction")) t.error("fraction", "give one of offset [s] and fraction [of the phase]");
  if (t.has("fraction")) {
    out.push_back(
        make_parameter(prefix, "fraction", ParameterTarget::Fraction, swing, read_source(t, "fraction", kFraction)));
  } else {
    out.push_back(make_parameter(prefix, "offset", ParameterTarget::Offset, swing,
                                 t.has("offset") ? read_source(t, "offset", kOffset)
                                                 : ParameterSource{std::vector<double>{0.05}}));
  }
  out.push_back(make_parameter(prefix, "direction_deg", ParameterTarget::DirectionDeg, swing,
                               read_source(t, "direction_deg", kDirection)));
  if (command == CampaignCommand::Run) {
    const std::string key(to_string(unit));
    out.push_back(
        make_parameter(prefix, key.c_str(), ParameterTarget::Impulse, swing, read_source(t, key, unit_range(unit))));
  }
  out.push_back(make_parameter(prefix, "duration", ParameterTarget::Duration, swing,
                               t.has("duration") ? read_source(t, "duration", kDuration)
                                                 : ParameterSource{std::vector<double>{0.1}}));
}

/// The gait numbers given as a list, a grid or a distribution, as parameters
/// gait.<key> in kGaitNumbers order (read_gait reads the others into the base
/// episode). Max-push takes one gait: its results have no gait columns.
std::vector<Parameter> read_gait_parameters(io::StrictTomlTable& gait, CampaignCommand command) {
  std::vector<Parameter> out;
  for (const episode::GaitNumberKey& n : episode::kGaitNumbers) {
    const std::string key(n.key);
    if (!gait.has(key) || !varies(gait, key)) continue;
    if (command == CampaignCommand::MaxPush)
      gait.error(key,
                 "max-push takes one value here (a list, a grid or a distribution of the gait is for `dcmstress run`)");
    Parameter p = make_parameter("gait", key.c_str(), ParameterTarget::Gait, false,
                                 read_source(gait, key, Range{n.lower, n.upper, n.unit}));
    p.gait = n.number;
    out.push_back(std::move(p));
  }
  return out;
}

/// The push's size in another unit than the campaign's, as a table axis (its values known once the robot is).
bool read_push_axis(io::StrictTomlTable& t, const char* key, const char* edges_key, const CampaignSpec& spec,
                    TableAxis& axis) {
  const std::optional<PushUnit> unit =
      axis.parameter.starts_with("push.") ? push_unit_from_name(axis.parameter.substr(5)) : std::nullopt;
  if (!unit || !push_size_column(spec)) return false;
  axis.push_unit = unit;
  if (*unit == spec.push_unit) return false;  // the parameter itself
  if (t.has(edges_key)) {
    axis.edges = t.numbers(edges_key, 2, -1e6, 1e6, unit_symbol(*unit));
    if (!std::is_sorted(axis.edges.begin(), axis.edges.end()) ||
        std::adjacent_find(axis.edges.begin(), axis.edges.end()) != axis.edges.end())
      t.error(edges_key, "bin edges must be strictly ascending");
  } else if (!spec.parameters[*push_size_column(spec)].is_list()) {
    t.error(key, axis.parameter + " is a distribution: give " + edges_key + " (bin edges)");
  }
  return true;
}

/// The keys of a world table (episode::kWorldTables).
std::span<const std::string_view> world_keys(std::string_view table) {
  if (table == "ground") return episode::kGroundKeys;
  if (table == "obstacle") return episode::kObstacleKeys;
  if (table == "model") return episode::kModelKeys;
  return episode::kSensingKeys;
}

/// The numbers of [ground], [obstacle], [model] and [sensing] given as a list,
/// a grid or a distribution, as parameters <table>.<key> in kWorldNumbers
/// order (episode::read_world reads the others into the base episode).
/// Max-push takes one world: its results have no world columns.
std::vector<Parameter> read_world_parameters(io::StrictTomlTable& root, CampaignCommand command) {
  std::vector<Parameter> out;
  for (const std::string_view name : episode::kWorldTables) {
    if (!root.has(name)) continue;
    io::StrictTomlTable t = root.table(name, world_keys(name));
    for (const episode::WorldNumberKey& n : episode::kWorldNumbers) {
      const std::string key(n.key);
      if (n.table != name || !t.has(key) || !varies(t, key)) continue;
      if (command == CampaignCommand::MaxPush)
        t.error(key, "max-push takes one value here (a list, a grid or a distribution of the world is for "
                     "`dcmstress run`)");
      Parameter p = make_parameter(std::string(name), key.c_str(), ParameterTarget::World, false,
                                   read_source(t, key, Range{n.lower, n.upper, n.unit, n.open_lower, n.integer}));
      p.world = n.number;
      out.push_back(std::move(p));
    }
  }
  return out;
}

TableAxis read_axis(io::StrictTomlTable& t, const char* key, const char* edges_key, const std::string& fallback,
                    const CampaignSpec& spec) {
  const std::vector<Parameter>& parameters = spec.parameters;
  TableAxis axis;
  axis.parameter = t.has(key) ? t.string(key) : fallback;
  if (axis.parameter.empty()) {
    if (t.has(edges_key)) t.error(edges_key, std::string("bin edges of no parameter: give ") + key);
    return axis;
  }
  if (axis.parameter == kSwingTouchdownErrorAxis) {
    axis.result = true;
    if (!t.has(edges_key)) t.error(key, axis.parameter + " is a result: give " + edges_key + " (bin edges, m)");
    axis.edges = t.numbers(edges_key, 2, -10.0, 10.0, "m");
    if (!std::is_sorted(axis.edges.begin(), axis.edges.end()) ||
        std::adjacent_find(axis.edges.begin(), axis.edges.end()) != axis.edges.end())
      t.error(edges_key, "bin edges must be strictly ascending");
    return axis;
  }
  if (read_push_axis(t, key, edges_key, spec, axis)) return axis;
  const auto p =
      std::find_if(parameters.begin(), parameters.end(), [&](const Parameter& q) { return q.name == axis.parameter; });
  if (p == parameters.end()) {
    std::string names;
    for (const Parameter& q : parameters) names += (names.empty() ? "" : ", ") + q.name;
    for (PushUnit unit : other_push_units(spec)) names += ", " + push_column_name(unit);
    names += std::string(names.empty() ? "" : ", ") + kSwingTouchdownErrorAxis;
    const std::string table = axis.parameter.substr(0, axis.parameter.find('.'));
    const bool plain = table == "gait" || std::find(episode::kWorldTables.begin(), episode::kWorldTables.end(),
                                                    table) != episode::kWorldTables.end();
    t.error(key, "'" + axis.parameter + "' is not a parameter of this campaign (allowed: " + names + ")" +
                     (plain ? "; a " + table + " key is a parameter when it is a list, a grid or a distribution" : ""));
  }
  if (t.has(edges_key)) {
    axis.edges = t.numbers(edges_key, 2, -1e6, 1e6, "");
    if (!std::is_sorted(axis.edges.begin(), axis.edges.end()) ||
        std::adjacent_find(axis.edges.begin(), axis.edges.end()) != axis.edges.end())
      t.error(edges_key, "bin edges must be strictly ascending");
    const auto [lo, hi] = span(*p);
    if (lo < axis.edges.front() || hi > axis.edges.back())
      t.error(edges_key, "the edges must cover every value of " + axis.parameter + " (from " + p->format(lo) + " to " +
                             p->format(hi) + ")");
  } else if (!p->is_list()) {
    t.error(key, axis.parameter + " is a distribution: give " + edges_key + " (bin edges)");
  }
  return axis;
}

/// The keys a max-push campaign may not have, and the [push] it needs.
void reject_max_push_keys(const io::StrictTomlTable& root) {
  if (!root.has("push")) root.error("push", "missing: max-push searches the impulse of a [push]");
  if (root.has("swing_disturbance"))
    root.error("swing_disturbance", "not supported by max-push (it searches the impulse of the push alone)");
  if (root.has("samples"))
    root.error("samples", "not used by max-push (no distributions; the push timings to sample go in [max_push])");
  if (root.has("table"))
    root.error("table", "not used by max-push (its results are per strategy, direction and push timing)");
  if (root.has("compare"))
    root.error("compare", "not used by max-push (it compares no pairs: each strategy has its own search)");
}

/// Max-push searches at one push timing and duration (the timings to sample
/// go in [max_push]) over a direction, a list or a grid of them.
void require_single_timing(const io::StrictTomlTable& t, const std::vector<Parameter>& parameters) {
  for (const Parameter& p : parameters) {
    const std::string key = p.name.substr(p.name.find('.') + 1);
    if (p.target == ParameterTarget::DirectionDeg) {
      if (!p.is_list()) t.error(key, "max-push takes a direction, a list or a grid (not a distribution)");
    } else if (!p.is_list() || p.values().size() != 1) {
      t.error(
          key,
          "max-push takes one value here (the push timings to sample go in [max_push] phase_steps, ss_phases, ds_phases)");
    }
  }
}

/// [table] indicators: names of episodes.csv's indicators, each once.
std::vector<std::string> read_indicators(io::StrictTomlTable& table) {
  std::vector<std::string> names = table.strings("indicators", 1);
  std::string allowed;
  for (const Indicator& i : indicators()) allowed += (allowed.empty() ? "" : ", ") + std::string(i.name);
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (!find_indicator(names[k]))
      table.error("indicators", "'" + names[k] + "' is not an indicator (allowed: " + allowed + ")");
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(k), names[k]) !=
        names.begin() + static_cast<std::ptrdiff_t>(k))
      table.error("indicators", "'" + names[k] + "' is named twice");
  }
  return names;
}

// `compare = [["a", "b"], ...]`: b against a, both listed strategies, each pair once.
std::vector<Comparison> read_comparisons(io::StrictTomlTable& root, const std::vector<control::Strategy>& strategies) {
  const auto index_of = [&](const std::string& name) {
    for (std::size_t s = 0; s < strategies.size(); ++s)
      if (control::strategy_name(strategies[s]) == name) return s;
    root.error("compare", "'" + name + "' is not one of the campaign's strategies");
  };
  std::vector<Comparison> out;
  for (const auto& [a, b] : root.string_pairs("compare", 1)) {
    const Comparison c{index_of(a), index_of(b)};
    if (c.a == c.b) root.error("compare", "['" + a + "', '" + b + "'] compares a strategy with itself");
    if (std::find(out.begin(), out.end(), c) != out.end())
      root.error("compare", "['" + a + "', '" + b + "'] is listed twice");
    out.push_back(c);
  }
  return out;
}

}  // namespace

CampaignSpec read_campaign_document(const toml::table& document, const std::filesystem::path& file,
                                    CampaignCommand command, const CampaignExtras& extras) {
  io::StrictTomlTable root(document, file, "",
                           {"robot", "engine", "controller", "strategies", "compare", "seed", "samples", "stand_time",
                            "gait", "push", "swing_disturbance", "termination", "table", "max_push", "ground",
                            "obstacle", "model", "sensing"});
  const bool max_push = command == CampaignCommand::MaxPush;
  if (!max_push && root.has("max_push"))
    root.error(
        "max_push",
        "a max-push campaign: search it with `dcmstress max-push` (`dcmstress run` takes push.impulse and no [max_push])");
  if (max_push) reject_max_push_keys(root);
  CampaignSpec spec;
  episode::EpisodeSpec& base = spec.base;
  if (root.has("robot")) base.robot = root.string("robot");
  if (root.has("engine")) base.engine = episode::parse_engine(root.string("engine"), root.where("engine"));
  if (root.has("controller"))
    base.controller = episode::parse_controller(root.string("controller"), root.where("controller"));
  for (const std::string& name : root.strings("strategies", 1)) {
    const auto strategy = control::strategy_from_name(name);
    if (!strategy)
      root.error(
          "strategies",
          "'" + name +
              "' is not a strategy (allowed: ankle, ankle+stepping, ankle+stepping-ss, each optionally with /no-stumble)");
    for (const control::Strategy& s : spec.strategies)
      if (control::strategy_name(s) == name) root.error("strategies", "'" + name + "' is listed twice");
    spec.strategies.push_back(*strategy);
  }
  if (root.has("compare")) spec.compare = read_comparisons(root, spec.strategies);
  if (!max_push || root.has("seed")) {
    const double seed = root.number("seed", 0, 9007199254740991.0, "(integer)");
    if (seed != std::floor(seed)) root.error("seed", "must be a whole number");
    spec.seed = static_cast<std::uint64_t>(seed);
  }
  if (root.has("samples")) {
    const double samples = root.number("samples", 1, 1e6, "(draws)");
    if (samples != std::floor(samples)) root.error("samples", "must be a whole number");
    spec.samples = static_cast<std::size_t>(samples);
  }
  if (root.has("stand_time")) base.stand_time = root.number("stand_time", 0.0, 60.0, "s");
  std::vector<Parameter> gait_parameters;
  if (root.has("gait")) {
    io::StrictTomlTable gait = root.table("gait", episode::kGaitKeys);
    episode::read_gait(gait, base, true);
    gait_parameters = read_gait_parameters(gait, command);
  }
  if (root.has("push")) {
    io::StrictTomlTable t = root.table("push", {"link", "point", "step", "phase", "offset", "fraction", "direction_deg",
                                                "impulse", "delta_v", "dcm_offset", "duration"});
    base.push = episode::Push{};
    if (t.has("link")) base.push->link = t.string("link");
    if (t.has("point")) base.push->force.point = t.vector<3>("point", -2.0, 2.0, "m");
    for (PushUnit unit : kPushUnits)
      if (max_push && t.has(to_string(unit)))
        t.error(to_string(unit),
                "not used by max-push, which searches the impulse (give its range as [max_push] min and max)");
    if (!max_push) spec.push_unit = read_push_unit(t);
    read_perturbation(t, false, command, spec.push_unit, spec.parameters);
    if (max_push) require_single_timing(t, spec.parameters);
  }
  if (root.has("swing_disturbance")) {
    io::StrictTomlTable t = root.table("swing_disturbance", {"point", "step", "offset", "fraction", "direction_deg",
                                                             "impulse", "delta_v", "dcm_offset", "duration"});
    for (const char* key : {"delta_v", "dcm_offset"})
      if (t.has(key))
        t.error(key,
                "the swing-foot disturbance is given as impulse [N s] only: it acts on the foot, not on the CoM, so "
                "it has no CoM velocity change or DCM offset to give (allowed: impulse)");
    base.swing_disturbance = episode::SwingDisturbance{};
    if (t.has("point")) {
      base.swing_disturbance->at_sole = false;
      base.swing_disturbance->force.point = t.vector<3>("point", -2.0, 2.0, "m");
    }
    read_perturbation(t, true, command, PushUnit::Impulse, spec.parameters);
  }
  for (Parameter& p : gait_parameters) spec.parameters.push_back(std::move(p));
  episode::read_world(root, base, true);
  for (Parameter& p : read_world_parameters(root, command)) spec.parameters.push_back(std::move(p));
  spec.world_tables = std::any_of(episode::kWorldTables.begin(), episode::kWorldTables.end(),
                                  [&root](std::string_view name) { return root.has(name); });
  base.seed = spec.seed;
  if (root.has("termination"))
    episode::read_termination(root.table("termination", episode::kTerminationKeys), base.termination);

  // The default axes: the direction and the impulse of the push (of the swing
  // disturbance if there is no push); a walk-only campaign: no binning.
  const char* prefix = base.push ? "push." : base.swing_disturbance ? "swing." : nullptr;
  const std::string x_default = prefix ? prefix + std::string("direction_deg") : std::string();
  const std::string y_default =
      prefix ? prefix + std::string(to_string(base.push ? spec.push_unit : PushUnit::Impulse)) : std::string();
  if (root.has("table")) {
    io::StrictTomlTable table = root.table("table", {"x", "y", "x_edges", "y_edges", "indicators", "plot"});
    spec.x = read_axis(table, "x", "x_edges", x_default, spec);
    spec.y = read_axis(table, "y", "y_edges", y_default, spec);
    if (table.has("indicators")) spec.indicators = read_indicators(table);
    if (table.has("plot")) spec.plot = read_table_plot(table, spec);
  } else if (!max_push && prefix) {  // max-push has no tables
    spec.x.parameter = x_default;
    spec.y.parameter = y_default;
    if (base.push && push_size_column(spec)) spec.y.push_unit = spec.push_unit;
    for (const TableAxis* axis : {&spec.x, &spec.y}) {
      const auto p = std::find_if(spec.parameters.begin(), spec.parameters.end(),
                                  [&](const Parameter& q) { return q.name == axis->parameter; });
      if (!p->is_list())
        root.error("table", "missing: " + axis->parameter + " is a distribution, so [table] needs its bin edges");
    }
  }

  double episodes = static_cast<double>(spec.samples * spec.strategies.size());
  for (const Parameter& p : spec.parameters)
    if (p.is_list()) episodes *= static_cast<double>(p.values().size());
  if (episodes > kMaxEpisodes) root.error("samples", "the campaign has more than 1e8 episodes");
  if (extras) extras(root);
  return spec;
}

CampaignSpec parse_campaign_spec(const std::string& toml_text, const std::filesystem::path& file) {
  return read_campaign_document(io::parse_toml(toml_text, file), file, CampaignCommand::Run);
}

CampaignSpec load_campaign_spec(const std::filesystem::path& file) {
  return parse_campaign_spec(io::read_text_file(file), file);
}

}  // namespace dcmstress::campaign
