// SceneClassifier: the objects seen in one frame -> a probability
// distribution over the canonical room types (api::AllRoomTypes() order).
// No objects gives the uniform distribution.
//   EmbeddingClassifier   the paper's: cosine similarity of the description's
//                         sentence embedding to each room name's, softmax with
//                         a temperature fitted on validation data
//   NaiveBayesClassifier  object-presence naive Bayes counted on a train split
//                         (Laplace smoothing), the count-based baseline
//   MajorityClassifier    the train split's class frequencies (argmax: the
//                         majority class), the floor
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "agent/sbert/bert.h"
#include "agent/sbert/rooms.h"

namespace zsn::agent::sbert {

class SceneClassifier {
 public:
  virtual ~SceneClassifier() = default;
  virtual std::vector<double> Classify(const std::vector<std::string>& objects) const = 0;
  virtual std::string name() const = 0;
};

class EmbeddingClassifier final : public SceneClassifier {
 public:
  EmbeddingClassifier(std::shared_ptr<const SentenceEncoder> encoder, double temperature = 0.05,
                      std::string name = "sbert");
  std::vector<double> Classify(const std::vector<std::string>& objects) const override;
  std::string name() const override { return name_; }
  // Many at once (one batched forward pass).
  std::vector<std::vector<double>> ClassifyBatch(const std::vector<std::vector<std::string>>& object_lists) const;
  // Cosine similarity to each room name.
  std::vector<double> Similarities(const std::vector<std::string>& objects) const;
  // The temperature with the least negative log-likelihood on `samples` (a
  // grid over 0.005..2, log-spaced); sets and returns it.
  double FitTemperature(const std::vector<RoomSample>& samples);
  double temperature() const { return temperature_; }
  // The temperature saved beside a checkpoint (DIR/classifier.json,
  // "temperature"), 0.05 without one; a file that is not JSON is a FormatError.
  static double SavedTemperature(const std::string& dir);

 private:
  std::shared_ptr<const SentenceEncoder> encoder_;
  std::vector<std::vector<float>> rooms_;  // room-name embeddings
  double temperature_;
  std::string name_;
};

class NaiveBayesClassifier final : public SceneClassifier {
 public:
  explicit NaiveBayesClassifier(const std::vector<RoomSample>& train, double alpha = 1.0);
  std::vector<double> Classify(const std::vector<std::string>& objects) const override;
  std::string name() const override { return "naive-bayes"; }
  // The counts as JSON (rooms per class, rooms of each class holding each
  // object, alpha), written atomically; Load reads them back (errors name the
  // file and the field).
  void Save(const std::string& path) const;
  static NaiveBayesClassifier Load(const std::string& path);

 private:
  struct Empty {};
  explicit NaiveBayesClassifier(Empty) {}
  void SetPriors(size_t rooms);
  std::vector<double> log_prior_;
  std::vector<int> rooms_per_class_;
  std::map<std::string, std::vector<int>> present_;  // object -> rooms of each class containing it
  double alpha_;
};

class MajorityClassifier final : public SceneClassifier {
 public:
  explicit MajorityClassifier(const std::vector<RoomSample>& train);
  std::vector<double> Classify(const std::vector<std::string>& objects) const override;
  std::string name() const override { return "majority"; }

 private:
  std::vector<double> prior_;
};

struct EvalReport {
  int n = 0;
  double top1 = 0.0, top3 = 0.0;  // accuracy
  std::vector<int> support;       // per true class
  std::vector<int> correct;       // top-1 right, per true class
  std::vector<int> predicted;     // top-1 predictions per class
  std::vector<std::vector<int>> confusion;  // [true][predicted]
};

EvalReport Evaluate(const SceneClassifier& classifier, const std::vector<RoomSample>& samples);

}  // namespace zsn::agent::sbert
