#include "study/population.h"

#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/units.h"
#include "core/yaml_reader.h"

namespace ridersim::study {

// ------------------------------------------------------------------------------------------ model

double SexModel::massMean() const { return massMedian * std::exp(0.5 * logMassSd * logMassSd); }

bool Interval::contains(double value) const {
  return (!min || value >= *min) && (!max || value <= *max);
}

const SexModel& Population::of(Sex sex) const {
  const auto found = sexes.find(sex);
  if (found == sexes.end())
    throw InputError("sex", fmt::format("population '{}' ({}) has no {} subjects", name, file,
                                        anthropometry::sexName(sex)));
  return found->second;
}

// ----------------------------------------------------------------------------------------- loader

namespace {

using yaml::Node;
using yaml::Range;

/// The percentiles a file may list: those NCHS tabulates (ANSUR II's 5th, 50th, 95th are among them).
const std::vector<double> kPercentileRanks = {5, 10, 15, 25, 50, 75, 85, 90, 95};

std::string percentileKey(double rank, const std::string& unit) {
  return fmt::format("p{:g}_{}", rank, unit);
}

/// A survey's mean and percentiles of one quantity, in the survey's own unit `unit` (converted by `toSI`).
PublishedStatistics readPublished(const Node& n, const std::string& unit, double toSI) {
  const std::string meanKey = "mean_" + unit;
  std::vector<std::string> keys = {meanKey};
  for (double rank : kPercentileRanks) keys.push_back(percentileKey(rank, unit));
  n.onlyKeys(keys);

  PublishedStatistics s;
  // Adult statures and masses, in the survey's unit.
  const Range values = unit == "cm" ? Range::closed(50, 275) : Range::closed(10, 400);
  if (n.has(meanKey)) s.mean = n.number(meanKey, values, toSI);
  double previous = -std::numeric_limits<double>::infinity();
  for (double rank : kPercentileRanks) {
    const std::string key = percentileKey(rank, unit);
    if (!n.has(key)) continue;
    const double value = n.number(key, values, toSI);
    if (!std::isfinite(value)) continue;
    // A higher rank below a lower one is a transcription slip.
    if (value <= previous)
      n.errorAt(key, fmt::format("must exceed the lower percentiles listed before it ({:g} {})",
                                 previous / toSI, unit));
    previous = value;
    s.percentiles[rank] = value;
  }
  return s;
}

/// The correlation of H and ln M: a correlation of +-1 would make mass a function of height.
double readCorrelation(const Node& n, const std::string& key) {
  const double rho = n.number(key, Range::any());  // bounded strictly below
  if (std::isfinite(rho) && !(std::abs(rho) < 1))
    n.errorAt(key, fmt::format("expected a number strictly between -1 and 1, found {:g}", rho));
  return rho;
}

SexModel readSex(const Node& n) {
  n.onlyKeys({"height", "mass", "height_log_mass_correlation", "published"});
  SexModel m;
  const Node height = n.child("height");
  height.onlyKeys({"mean_m", "sd_m"});
  // Adult statures: the shortest and tallest adults on record lie well inside [0.5, 2.75] m.
  m.heightMean = height.number("mean_m", Range::closed(0.5, 2.75));
  m.heightSd = height.number("sd_m", Range::closed(1e-6, 0.5));

  const Node mass = n.child("mass");
  mass.onlyKeys({"median_kg", "log_sd"});
  m.massMedian = mass.number("median_kg", Range::closed(10, 400));
  m.logMassSd = mass.number("log_sd", Range::closed(1e-6, 1));

  m.correlation = readCorrelation(n, "height_log_mass_correlation");

  const Node published = n.child("published");
  published.onlyKeys({"height", "mass", "tables"});
  m.publishedHeight = readPublished(published.child("height"), "cm", units::kCentimetre);
  m.publishedMass = readPublished(published.child("mass"), "kg", 1.0);
  m.tables = published.text("tables");
  return m;
}

/// An optional [min, max] pair of a truncation.
Interval readInterval(const Node& n, const std::string& key, const Range& range) {
  Interval interval;
  if (!n.has(key)) return interval;
  const std::vector<double> ends = n.numbers(key, range);
  if (ends.size() != 2) {
    n.errorAt(key, fmt::format("expected [min, max], found {} numbers", ends.size()));
    return interval;
  }
  if (std::isfinite(ends[0]) && std::isfinite(ends[1]) && ends[0] >= ends[1])
    n.errorAt(key, fmt::format("min ({:g}) must be below max ({:g})", ends[0], ends[1]));
  interval.min = ends[0];
  interval.max = ends[1];
  return interval;
}

std::optional<Bounds> readTruncation(const Node& root) {
  const std::optional<Node> n = root.optionalChild("truncation");
  if (!n) return std::nullopt;
  n->onlyKeys({"height_m", "mass_kg"});
  Bounds b;
  b.height = readInterval(*n, "height_m", Range::closed(0.5, 2.75));
  b.mass = readInterval(*n, "mass_kg", Range::closed(10, 400));
  return b;
}

Population readPopulation(yaml::Document& doc) {
  const Node root = doc.root();
  root.onlyKeys({"name", "format", "title", "source", "sexes", "truncation"});
  Population p;
  p.file = doc.file();
  p.name = root.text("name");
  root.choice("format", {"population"});
  p.title = root.text("title");
  p.source = root.text("source");

  const Node sexes = root.child("sexes");
  const std::vector<std::string> sexNames = namesOf<Sex>();
  sexes.onlyKeys(sexNames);
  for (const auto& [sex, name] : EnumNames<Sex>::table)
    if (sexes.has(std::string(name))) p.sexes[sex] = readSex(sexes.child(std::string(name)));
  if (sexes.valid() && p.sexes.empty())
    sexes.error(fmt::format("expected a block for {} or both", joinNames(sexNames, ", ")));

  p.truncation = readTruncation(root);
  doc.finish();
  return p;
}

}  // namespace

Population loadPopulation(const std::string& file) { return yaml::readFile(file, readPopulation); }

Population parsePopulation(const std::string& text, const std::string& name) {
  return yaml::readText(text, name, readPopulation);
}

// ---------------------------------------------------------------------------------------- sampler

namespace {

/// Standard normal deviates from a 64-bit Mersenne Twister, by the Box–Muller transform. Both the
/// engine's sequence (fixed by the C++ standard) and this transform are the same everywhere.
class NormalStream {
 public:
  explicit NormalStream(std::seed_seq& seeds) : engine_(seeds) {}

  /// Two independent standard normal deviates.
  std::pair<double, double> next() {
    const double radius = std::sqrt(-2.0 * std::log(openUnit()));
    const double angle = 2.0 * units::kPi * openUnit();
    return {radius * std::cos(angle), radius * std::sin(angle)};
  }

 private:
  /// Uniform on (0, 1]: the top 53 bits of a draw, plus one so that log() never sees 0.
  double openUnit() { return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53; }

  std::mt19937_64 engine_;
};

/// The stream of one sex: seeded from the seed's two 32-bit halves and the sex, so that the sexes
/// draw independently (std::seed_seq's mixing is specified by the standard, hence portable).
std::seed_seq seedsFor(std::uint64_t seed, Sex sex) {
  return std::seed_seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                       sex == Sex::Male ? 1u : 2u};
}

/// Height and mass from two independent standard deviates: (H, ln M) bivariate normal with
/// correlation rho (the Cholesky factor of its 2x2 correlation matrix).
SampledSubject subjectAt(const SexModel& m, Sex sex, double zHeight, double zIndependent) {
  const double zMass = m.correlation * zHeight + std::sqrt(1 - m.correlation * m.correlation) * zIndependent;
  return {sex, m.heightMean + m.heightSd * zHeight, m.massMedian * std::exp(m.logMassSd * zMass)};
}

bool inside(const std::optional<Bounds>& bounds, const SampledSubject& s) {
  return !bounds || (bounds->height.contains(s.height) && bounds->mass.contains(s.mass));
}

/// Bounds that accept fewer draws than this are a mistake (or a population far from the bounds).
constexpr long long kMaxRejectionsPerSubject = 1000;

/// Appends `count` subjects of `sex` inside `bounds`; returns the draws rejected.
long long drawSex(const Population& population, Sex sex, int count, std::uint64_t seed,
                  const std::optional<Bounds>& bounds, std::vector<SampledSubject>& out) {
  if (count == 0) return 0;
  const SexModel& model = population.of(sex);
  std::seed_seq seeds = seedsFor(seed, sex);
  NormalStream normals(seeds);
  const long long limit = kMaxRejectionsPerSubject * count;
  long long rejected = 0;
  for (int accepted = 0; accepted < count;) {
    const auto [z1, z2] = normals.next();
    const SampledSubject s = subjectAt(model, sex, z1, z2);
    if (inside(bounds, s)) {
      out.push_back(s);
      ++accepted;
    } else if (++rejected > limit) {
      throw InputError("bounds", fmt::format("the bounds accept fewer than 1 in {} draws of {} subjects "
                                             "of population '{}' ({})",
                                             kMaxRejectionsPerSubject, anthropometry::sexName(sex),
                                             population.name, population.file));
    }
  }
  return rejected;
}

}  // namespace

DrawResult drawSubjects(const Population& population, const DrawRequest& request) {
  if (request.count < 0)
    throw InputError("count", fmt::format("expected a number of subjects >= 0, found {}", request.count));
  if (!(request.maleShare >= 0 && request.maleShare <= 1))
    throw InputError("male_share", fmt::format("expected a share in [0, 1], found {:g}", request.maleShare));
  const std::optional<Bounds>& bounds = request.bounds ? request.bounds : population.truncation;
  const int males = static_cast<int>(std::lround(request.count * request.maleShare));

  DrawResult result;
  result.subjects.reserve(request.count);
  result.rejected += drawSex(population, Sex::Male, males, request.seed, bounds, result.subjects);
  result.rejected +=
      drawSex(population, Sex::Female, request.count - males, request.seed, bounds, result.subjects);
  return result;
}

SampledSubject percentileSubject(const Population& population, Sex sex, double percentile) {
  if (!(percentile > 0 && percentile < 100))
    throw InputError("percentile", fmt::format("expected a percentile in (0, 100), found {:g}", percentile));
  const SexModel& m = population.of(sex);
  const double z = normalQuantile(percentile / 100);
  return {sex, m.heightMean + m.heightSd * z, m.massMedian * std::exp(m.logMassSd * z)};
}

// ------------------------------------------------------------------------------- normal quantile

namespace {

/// Acklam's rational approximation to Phi^-1 (relative error below 1.2e-9), before refinement.
double acklamQuantile(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  auto tail = [&](double q) {  // the lower tail at q = sqrt(-2 ln p)
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  };
  if (p < kLow) return tail(std::sqrt(-2 * std::log(p)));
  if (p > 1 - kLow) return -tail(std::sqrt(-2 * std::log1p(-p)));
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

}  // namespace

double normalQuantile(double p) {
  if (!(p > 0 && p < 1))
    throw InputError("percentile", fmt::format("expected a probability in (0, 1), found {:g}", p));
  const double x = acklamQuantile(p);
  // One Halley step on Phi(x) - p = 0 brings the approximation to full double precision.
  const double error = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = error * std::sqrt(2 * units::kPi) * std::exp(0.5 * x * x);
  return x - u / (1 + 0.5 * x * u);
}

}  // namespace ridersim::study
