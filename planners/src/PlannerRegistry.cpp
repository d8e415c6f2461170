#include "cgrasp/planners/PlannerRegistry.h"

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "cgrasp/common/InputError.h"
#include "cgrasp/planners/GraspConnect.h"
#include "cgrasp/planners/RAMP.h"

namespace cgrasp {

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace {
template <class P>
ob::PlannerPtr stock(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

// BIT* and ABIT* of OMPL 1.5.2 prune the start and the goal of a direct start-goal solution
// when there are several goals and the heuristic is exact for it, then dereference them
// (segfault in BITstar::bestPathFromGoalToStart; ompl/ompl#949, fixed by #1070 after 1.5.2).
// Grasp problems have both, so graph pruning starts off here; `--param use_graph_pruning=1` turns
// it on.
template <class P>
ob::PlannerPtr informedTree(const ob::SpaceInformationPtr& si) {
  auto planner = std::make_shared<P>(si);
  planner->setPruning(false);
  return planner;
}

/// The built-in planners: a constant table rather than a map of std::function, so that a
/// process that plans once does not build forty allocators to use one.
struct BuiltIn {
  const char* name;
  ob::PlannerPtr (*make)(const ob::SpaceInformationPtr&);
};

// Stock planners that need only a SpaceInformation. Left out: CForest (wraps other
// planners), QRRT (needs a sequence of spaces), TSRRT (a task space), VFRRT (a vector
// field), XXL (a decomposition), the experience planners (a database), and pSBL: OMPL
// 1.5.2's pSBL plans only to a single GoalState ("Unknown type of goal" with any goal
// region), so it could never solve a grasp problem.
constexpr BuiltIn kBuiltIns[] = {
    {"RRTConnect", stock<og::RRTConnect>},
    {"RRT", stock<og::RRT>},
    {"RRTstar", stock<og::RRTstar>},
    {"InformedRRTstar", stock<og::InformedRRTstar>},
    {"SORRTstar", stock<og::SORRTstar>},
    {"RRTsharp", stock<og::RRTsharp>},
    {"RRTXstatic", stock<og::RRTXstatic>},
    {"LBTRRT", stock<og::LBTRRT>},
    {"LazyLBTRRT", stock<og::LazyLBTRRT>},
    {"LazyRRT", stock<og::LazyRRT>},
    {"TRRT", stock<og::TRRT>},
    {"BiTRRT", stock<og::BiTRRT>},
    {"pRRT", stock<og::pRRT>},
    {"BITstar", informedTree<og::BITstar>},
    {"ABITstar", informedTree<og::ABITstar>},
    {"AITstar", stock<og::AITstar>},
    {"PRM", stock<og::PRM>},
    {"PRMstar", stock<og::PRMstar>},
    {"LazyPRM", stock<og::LazyPRM>},
    {"LazyPRMstar", stock<og::LazyPRMstar>},
    {"SPARS", stock<og::SPARS>},
    {"SPARStwo", stock<og::SPARStwo>},
    {"FMT", stock<og::FMT>},
    {"BFMT", stock<og::BFMT>},
    {"KPIECE1", stock<og::KPIECE1>},
    {"BKPIECE1", stock<og::BKPIECE1>},
    {"LBKPIECE1", stock<og::LBKPIECE1>},
    {"EST", stock<og::EST>},
    {"BiEST", stock<og::BiEST>},
    {"ProjEST", stock<og::ProjEST>},
    {"SBL", stock<og::SBL>},
    {"STRIDE", stock<og::STRIDE>},
    {"PDST", stock<og::PDST>},
    {"SST", stock<og::SST>},
    {"RLRT", stock<og::RLRT>},
    {"BiRLRT", stock<og::BiRLRT>},
    // cgrasp's planners.
    {"RAMP", stock<RAMP>},
    {"GraspConnect", stock<GraspConnect>},
};

const BuiltIn* builtIn(const std::string& name) {
  for (const BuiltIn& b : kBuiltIns) {
    if (name == b.name) return &b;
  }
  return nullptr;
}

std::string join(const std::vector<std::string>& names) {
  std::ostringstream os;
  for (size_t i = 0; i < names.size(); ++i) os << (i ? ", " : "") << names[i];
  return os.str();
}
}  // namespace

PlannerRegistry& PlannerRegistry::instance() {
  static PlannerRegistry registry;
  return registry;
}

void PlannerRegistry::add(const std::string& name, PlannerAllocator allocator) {
  allocators_[name] = std::move(allocator);
}

bool PlannerRegistry::contains(const std::string& name) const {
  return allocators_.count(name) > 0 || builtIn(name) != nullptr;
}

std::vector<std::string> PlannerRegistry::names() const {
  std::set<std::string> out;
  for (const BuiltIn& b : kBuiltIns) out.insert(b.name);
  for (const auto& entry : allocators_) out.insert(entry.first);
  return {out.begin(), out.end()};
}

ob::PlannerPtr PlannerRegistry::allocate(const std::string& name, const ob::SpaceInformationPtr& si,
                                         const PlannerParameters& parameters) const {
  // A planner added under a built-in name replaces it.
  const auto it = allocators_.find(name);
  const BuiltIn* stock_planner = it == allocators_.end() ? builtIn(name) : nullptr;
  if (it == allocators_.end() && stock_planner == nullptr) {
    throw InputError("unknown planner '" + name + "' (known: " + join(names()) + ")");
  }
  ob::PlannerPtr planner = stock_planner ? stock_planner->make(si) : it->second(si);
  // Benchmark logs and Planner Arena key on the name: make it the one the user asked for
  // (OMPL's own "RRT#" is registered as RRTsharp).
  planner->setName(name);
  setPlannerParameters(*planner, parameters);
  return planner;
}

namespace {
/// The numeric range a parameter declares ("lo:hi" or "lo:step:hi"; integral when no
/// field has a decimal point), or nothing for other suggestions ("0,1", empty).
struct DeclaredRange {
  double lo = 0.0, hi = 0.0;
  bool integral = false;
};
std::optional<DeclaredRange> declaredRange(const std::string& suggestion) {
  if (suggestion.find(':') == std::string::npos) return std::nullopt;
  std::vector<double> fields;
  std::stringstream in(suggestion);
  std::string field;
  while (std::getline(in, field, ':')) {
    char* end = nullptr;
    const double x = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0' || !std::isfinite(x)) return std::nullopt;
    fields.push_back(x);
  }
  if (fields.size() < 2 || fields.size() > 3) return std::nullopt;
  DeclaredRange range{fields.front(), fields.back(),
                      suggestion.find_first_of(".eE") == std::string::npos};
  if (!(range.lo <= range.hi)) return std::nullopt;
  return range;
}
}  // namespace

void setPlannerParameters(ob::Planner& planner, const PlannerParameters& parameters) {
  for (const auto& [key, value] : parameters) {
    if (!planner.params().hasParam(key)) {
      std::vector<std::string> known;
      planner.params().getParamNames(known);
      throw InputError("planner " + planner.getName() + " has no parameter '" + key +
                       "' (known: " + join(known) + ")");
    }
    // OMPL parses numbers with lexical_cast, which takes "nan" and "inf": a planner with
    // range=nan runs forever, so non-finite values are refused here.
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && *end == '\0' && !std::isfinite(number)) {
      throw InputError("planner " + planner.getName() + ": parameter " + key +
                       " must be finite, got '" + value + "'");
    }
    // OMPL's setters take any number their type holds, and some planners crash on values
    // outside the range they declare (pRRT with 0 threads, STRIDE of degree 0): keep to it.
    const auto range = declaredRange(planner.params()[key].getRangeSuggestion());
    if (range && end != value.c_str() && *end == '\0' &&
        (number < range->lo || number > range->hi ||
         (range->integral && number != std::floor(number)))) {
      std::ostringstream message;
      message << "planner " << planner.getName() << ": parameter " << key << " must be "
              << (range->integral ? "an integer " : "") << "in [" << range->lo << ", " << range->hi
              << "], got '" << value << "'";
      throw InputError(message.str());
    }
    bool set = false;
    try {
      set = planner.params().setParam(key, value);
    } catch (const std::exception& e) {
      // A setter that checks its range (GraspConnect's fractions) says why.
      throw InputError("planner " + planner.getName() + ": parameter " + key +
                       " rejects the value '" + value + "' (" + e.what() + ")");
    }
    if (!set) {
      throw InputError("planner " + planner.getName() + ": parameter " + key +
                       " rejects the value '" + value + "'");
    }
  }
}

PlannerParameters parsePlannerParameters(const std::vector<std::string>& assignments) {
  PlannerParameters out;
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == a.size()) {
      throw InputError("--param '" + a + "': expected name=value");
    }
    if (!out.emplace(a.substr(0, eq), a.substr(eq + 1)).second) {
      throw InputError("--param " + a.substr(0, eq) + ": given twice");
    }
  }
  return out;
}

}  // namespace cgrasp
