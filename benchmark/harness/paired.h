// Paired comparisons of configurations that ran the same episodes: per pair of
// configurations (A against a reference B), over the episodes both ran, the
// mean difference A - B of SR, SPL, SoftSPL, SUC and EPP with a paired
// bootstrap 95% interval that resamples houses (the episodes of a house go
// together: benchmark/metrics/clustered.h), seeded; McNemar's exact test of the
// SR difference as a second opinion; and for SR, SPL and SoftSPL the minimum
// detectable difference (80% power, 5% level) from the observed discordance
// and the clustering (Student's t with houses - 1 degrees of freedom). A
// difference whose interval holds 0 is "cannot tell" below that size, not
// "no effect". `paired.csv` holds every configuration
// against the suite's reference; `zsonbench compare RESULTS A B` prints one pair.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "benchmark/metrics/clustered.h"
#include "benchmark/metrics/metrics.h"

namespace zsn::bench {

struct EpisodeScores {
  double success = 0.0;
  double spl = 0.0;
  double soft_spl = 0.0;
  std::optional<double> suc;  // policies with a room map only
  std::optional<double> epp;
  std::string house;  // the cluster: the episode's scene (empty: its own)
};
using ScoresByEpisode = std::map<std::string, EpisodeScores>;  // episode id -> scores

struct PairedComparison {
  std::string config;     // A
  std::string reference;  // B
  int n = 0;              // episodes both ran
  int houses = 0;         // their houses (the bootstrap's clusters)
  MeanInterval sr, spl, soft_spl;  // of A - B; n as above
  MeanInterval suc, epp;           // over the episodes where both have one (n = 0: none)
  McNemar mcnemar;                 // a_only: A succeeded and B did not
  Power sr_power, spl_power, soft_spl_power;  // of the differences: .mdd the minimum detectable difference
  Power suc_power, epp_power;
};

// Whether a paired difference can be told: "differs" when its interval lies
// clear of 0; otherwise "cannot tell (under X pts)": a true difference below
// `mdd` would often go unseen (80% power at it), so the tie is no evidence of no
// effect; "no difference in any episode" when every paired difference is 0;
// "cannot tell (too few houses for any power)" with one house, whatever the
// difference (its bootstrap interval is a point).
std::string Verdict(const MeanInterval& difference, const Power& power);

PairedComparison ComparePaired(const std::string& config, const ScoresByEpisode& a, const std::string& reference,
                               const ScoresByEpisode& b, uint64_t seed);

// The scores of episodes.csv text (columns found by header name): configuration
// -> episode -> scores; the house from the `scene` column (without one, the
// episode id before its last ':'). A file without the score columns is a
// FormatError naming `where`.
std::map<std::string, ScoresByEpisode> ReadScores(const std::string& episodes_csv, const std::string& where);

extern const char* const kPairedHeader;
std::string PairedRow(const PairedComparison& c);
// A few aligned lines for the terminal.
std::string FormatComparison(const PairedComparison& c);

}  // namespace zsn::bench
