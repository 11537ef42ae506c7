#include "benchmark/cli/sbert_commands.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/sbert/classifier.h"
#include "agent/sbert/train.h"
#include "agent/sbert/wordnet.h"
#include "scenes/furnish/furnisher.h"
#include "scenes/procgen/house_generator.h"
#include "benchmark/cli/training_log.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::cli {
namespace {

namespace fs = std::filesystem;
using namespace agent::sbert;

const char* kModels = "agent/sbert/models";

std::vector<RoomSample> Read(const std::vector<std::string>& files) {
  std::vector<RoomSample> all;
  for (const std::string& f : files) {
    RoomData d = ReadRoomSamples(f);
    all.insert(all.end(), d.samples.begin(), d.samples.end());
  }
  return all;
}

// The rooms of the first `houses` procgen-train houses (the recipe's seeds),
// furnished, as room samples: the furniture categories standing in each room.
std::vector<RoomSample> ProcgenRooms(int houses) {
  std::vector<RoomSample> out;
  for (int i = 0; i < houses; ++i) {
    scenes::Layout l = scenes::GenerateHouse(100000 + static_cast<uint64_t>(i));
    scenes::Furnish(l, 100000ULL * 1000003ULL + static_cast<uint64_t>(i));
    for (const scenes::Room& r : l.rooms) {
      RoomSample s;
      s.room = r.type;
      s.label = "procgen";
      for (const scenes::ObjectInstance& o : l.objects) {
        if (o.room == r.id) s.objects.emplace_back(api::ObjectCategoryText(o.category));
      }
      if (!s.objects.empty()) out.push_back(std::move(s));
    }
  }
  return out;
}

struct TrainArgs {
  std::string data = "../shared/data/mp3d-rooms", out = kModels;
  int pretrain_steps = 4000;
  uint64_t seed = 0;
  bool skip_pretrain = false;
  // The shipped model's settings: every train room a positive, no greedy pass,
  // lr 1e-4 (docs/sbert.md: with the base model made here, the paper's filter
  // keeps descriptions cut to one object and fine-tuning learns nothing).
  agent::sbert::FinetuneOptions finetune = [] {
    agent::sbert::FinetuneOptions f;
    f.positive_min = 0.0;
    f.greedy_max_drop = 0.0;
    f.lr = 1e-4;
    return f;
  }();
  int threads = 2;
  int procgen_houses = 100;  // the shipped model's setting
};

void Train(const TrainArgs& a) {
  SetTorchThreads(a.threads);
  const std::vector<std::string> train_files = {(fs::path(a.data) / "mp3d_rooms_mpcat40_train.jsonl").string(),
                                                (fs::path(a.data) / "mp3d_rooms_nyuClass_train.jsonl").string()};
  const std::vector<std::string> val_files = {(fs::path(a.data) / "mp3d_rooms_mpcat40_val.jsonl").string(),
                                              (fs::path(a.data) / "mp3d_rooms_nyuClass_val.jsonl").string()};
  std::vector<RoomSample> train = Read(train_files);
  const std::vector<RoomSample> val = Read(val_files);
  const size_t mp3d_train = train.size();
  if (a.procgen_houses > 0) {
    const std::vector<RoomSample> extra = ProcgenRooms(a.procgen_houses);
    train.insert(train.end(), extra.begin(), extra.end());
  }
  fs::create_directories(a.out);
  const std::string log_path = (fs::path(a.out) / "training_log.txt").string();
  // Fine-tuning an existing base model continues the log that made it.
  TrainingLog log_file(log_path, a.skip_pretrain && fs::exists(log_path) ? scenes::ReadFile(log_path) : std::string());
  auto log = [&](const std::string& line) { log_file(line); };
  log("zsonbench train sbert --seed " + std::to_string(a.seed) + " --pretrain-steps " + std::to_string(a.pretrain_steps) +
      (a.skip_pretrain ? " --skip-pretrain" : ""));
  log("rooms: " + std::to_string(mp3d_train) + " MP3D train + " + std::to_string(train.size() - mp3d_train) +
      " from " + std::to_string(a.procgen_houses) + " procgen-train houses, " + std::to_string(val.size()) +
      " validation");
  std::unique_ptr<SentenceEncoder> base;
  const std::string base_dir = (fs::path(a.out) / "base").string();
  if (a.skip_pretrain) {
    base = SentenceEncoder::Load(base_dir);
    log("base model: loaded from " + base_dir);
  } else {
    const std::vector<Synset> synsets = ReadWordNet(DefaultWordNetDir());
    const std::vector<TextPair> pairs = WordNetPairs(synsets);
    log("WordNet: " + std::to_string(synsets.size()) + " synsets, " + std::to_string(pairs.size()) + " pairs");
    // Object and room names join the vocabulary (train split only).
    std::vector<std::string> extra;
    for (const RoomSample& s : train) {
      extra.push_back(s.label);
      extra.push_back(Describe(s.objects));
    }
    for (api::RoomType r : api::AllRoomTypes()) extra.emplace_back(api::RoomTypeText(r));
    PretrainOptions po;
    po.config.hidden_size = 128;
    po.config.num_hidden_layers = 2;
    po.config.num_attention_heads = 4;
    po.config.intermediate_size = 384;
    po.config.max_position_embeddings = 48;
    po.vocab.size = 6000;
    po.steps = a.pretrain_steps;
    po.seed = a.seed;
    base = Pretrain(pairs, extra, po, log);
    base->Save(base_dir);
    log("base model saved to " + base_dir);
  }
  FinetuneOptions fo = a.finetune;
  fo.seed = a.seed;
  log("fine-tuning: positive-min " + std::to_string(fo.positive_min) + ", negative-max " +
      std::to_string(fo.negative_max) + ", greedy-max-drop " + std::to_string(fo.greedy_max_drop) + ", epochs " +
      std::to_string(fo.epochs) + ", lr " + std::to_string(fo.lr));
  TripletStats st;
  const std::vector<Triplet> triplets = MakeTriplets(*base, train, fo, &st);
  log("triplets: " + std::to_string(st.kept) + " of " + std::to_string(st.rooms) + " train rooms (" +
      std::to_string(st.not_positive) + " not positive for the base model, " + std::to_string(st.dropped_objects) +
      " objects dropped by the greedy pass)");
  std::unique_ptr<SentenceEncoder> tuned = Finetune(*base, triplets, val, fo, log);
  const std::string tuned_dir = (fs::path(a.out) / "rooms").string();
  tuned->Save(tuned_dir);
  // The temperatures, fitted on validation.
  for (const auto& [name, model] : {std::pair<std::string, const SentenceEncoder*>{"base", base.get()},
                                    std::pair<std::string, const SentenceEncoder*>{"rooms", tuned.get()}}) {
    EmbeddingClassifier c(std::shared_ptr<const SentenceEncoder>(model, [](const SentenceEncoder*) {}));
    const double t = c.FitTemperature(val);
    scenes::WriteFileAtomic((fs::path(a.out) / name / "classifier.json").string(),
                            nlohmann::json{{"temperature", t}}.dump(1) + "\n");
    log(name + ": temperature " + std::to_string(t) + ", validation top-1 " + std::to_string(Evaluate(c, val).top1));
  }
  log("fine-tuned model saved to " + tuned_dir);
}


struct EvalArgs {
  std::string data, model;
  std::vector<std::string> train;
  bool json = false;
};

void Eval(const EvalArgs& a) {
  const RoomData data = ReadRoomSamples(a.data);
  std::vector<std::string> train_files = a.train;
  if (train_files.empty()) {
    std::string t = a.data;
    const size_t at = t.rfind("_val");
    if (at == std::string::npos) throw Error("eval sbert: give --train FILE (cannot guess the train split of " + a.data + ")");
    t.replace(at, 4, "_train");
    train_files.push_back(t);
  }
  const std::vector<RoomSample> train = Read(train_files);
  std::vector<std::unique_ptr<SceneClassifier>> classifiers;
  const std::vector<std::string> models =
      a.model.empty() ? std::vector<std::string>{std::string(kModels) + "/base", std::string(kModels) + "/rooms"}
                      : std::vector<std::string>{a.model};
  for (const std::string& dir : models) {
    std::shared_ptr<const SentenceEncoder> enc = SentenceEncoder::Load(dir);
    const std::string name = a.model.empty() ? (fs::path(dir).filename() == "base" ? "sbert-base" : "sbert-finetuned")
                                             : "sbert(" + dir + ")";
    classifiers.push_back(std::make_unique<EmbeddingClassifier>(enc, EmbeddingClassifier::SavedTemperature(dir), name));
  }
  classifiers.push_back(std::make_unique<NaiveBayesClassifier>(train));
  classifiers.push_back(std::make_unique<MajorityClassifier>(train));
  const std::vector<api::RoomType> types = api::AllRoomTypes();
  nlohmann::json out = {{"data", a.data}, {"train", train_files}, {"rooms", data.samples.size()},
                        {"skipped_labels", data.unmapped}, {"classifiers", nlohmann::json::array()}};
  std::vector<EvalReport> reports;
  for (const auto& c : classifiers) {
    reports.push_back(Evaluate(*c, data.samples));
    const EvalReport& r = reports.back();
    nlohmann::json per_class = nlohmann::json::object();
    for (size_t k = 0; k < types.size(); ++k) {
      if (r.support[k] == 0 && r.predicted[k] == 0) continue;
      per_class[std::string(api::RoomTypeName(types[k]))] = {
          {"support", r.support[k]},
          {"recall", r.support[k] ? static_cast<double>(r.correct[k]) / r.support[k] : 0.0},
          {"precision", r.predicted[k] ? static_cast<double>(r.correct[k]) / r.predicted[k] : 0.0}};
    }
    out["classifiers"].push_back({{"name", c->name()}, {"top1", r.top1}, {"top3", r.top3}, {"n", r.n},
                                  {"per_class", per_class}, {"confusion", r.confusion}});
  }
  out["room_types"] = nlohmann::json::array();
  for (api::RoomType t : types) out["room_types"].push_back(std::string(api::RoomTypeName(t)));
  if (a.json) {
    std::printf("%s\n", out.dump(1).c_str());
    return;
  }
  std::printf("%s: %zu rooms", a.data.c_str(), data.samples.size());
  int skipped = 0;
  for (const auto& [label, n] : data.unmapped) skipped += n;
  if (skipped) std::printf(" (%d with labels outside the taxonomy skipped)", skipped);
  std::printf("\n\n%-40s %7s %7s\n", "classifier", "top-1", "top-3");
  for (size_t i = 0; i < classifiers.size(); ++i) {
    std::printf("%-40s %6.1f%% %6.1f%%\n", classifiers[i]->name().c_str(), 100 * reports[i].top1, 100 * reports[i].top3);
  }
  // Per class and the confusion matrix of the first (the fine-tuned or given) model... and each other.
  for (size_t i = 0; i < classifiers.size(); ++i) {
    const EvalReport& r = reports[i];
    std::printf("\n%s: per class (true rooms)\n%-14s %7s %7s %9s\n", classifiers[i]->name().c_str(), "room", "n",
                "recall", "precision");
    for (size_t k = 0; k < types.size(); ++k) {
      if (r.support[k] == 0 && r.predicted[k] == 0) continue;
      std::printf("%-14s %7d %6.1f%% %8.1f%%\n", std::string(api::RoomTypeName(types[k])).c_str(), r.support[k],
                  r.support[k] ? 100.0 * r.correct[k] / r.support[k] : 0.0,
                  r.predicted[k] ? 100.0 * r.correct[k] / r.predicted[k] : 0.0);
    }
    std::printf("confusion (rows true, columns predicted):\n%-14s", "");
    std::vector<size_t> shown;
    for (size_t k = 0; k < types.size(); ++k) {
      if (r.support[k] || r.predicted[k]) shown.push_back(k);
    }
    for (size_t k : shown) std::printf(" %5.5s", std::string(api::RoomTypeName(types[k])).c_str());
    std::printf("\n");
    for (size_t t : shown) {
      std::printf("%-14s", std::string(api::RoomTypeName(types[t])).c_str());
      for (size_t p : shown) std::printf(" %5d", r.confusion[t][p]);
      std::printf("\n");
    }
  }
}

}  // namespace

// The naive Bayes room classifier the EAM can use (room_classifier =
// naive-bayes), counted on the rooms the fine-tuned encoder was trained on;
// object names are put in the taxonomy's words where the taxonomy knows them
// ("tv" -> "tv monitor"), as the EAM's scene descriptions use them.
struct NaiveBayesArgs {
  std::string data = "../shared/data/mp3d-rooms";
  std::string out = std::string(kModels) + "/naive_bayes.json";
  int procgen_houses = 100;
  double alpha = 1.0;
};

void TrainNaiveBayes(const NaiveBayesArgs& a) {
  std::vector<RoomSample> train = Read({(fs::path(a.data) / "mp3d_rooms_mpcat40_train.jsonl").string(),
                                        (fs::path(a.data) / "mp3d_rooms_nyuClass_train.jsonl").string()});
  const size_t mp3d = train.size();
  const std::vector<RoomSample> extra = ProcgenRooms(a.procgen_houses);
  train.insert(train.end(), extra.begin(), extra.end());
  int renamed = 0;
  for (RoomSample& s : train) {
    for (std::string& o : s.objects) {
      std::optional<api::ObjectCategory> c = api::ObjectFromMpcat40(api::NormalizeLabel(o));
      if (!c) c = api::ObjectCategoryFromName(api::NormalizeLabel(o));
      if (c && o != api::ObjectCategoryText(*c)) {
        o = std::string(api::ObjectCategoryText(*c));
        ++renamed;
      }
    }
  }
  const NaiveBayesClassifier nb(train, a.alpha);
  nb.Save(a.out);
  std::printf("naive Bayes: %zu MP3D train rooms + %zu from %d procgen-train houses (%d object names put in the "
              "taxonomy's words), alpha %.2f -> %s\n",
              mp3d, extra.size(), a.procgen_houses, renamed, a.alpha, a.out.c_str());
}

void AddSbertCommands(CLI::App& train, CLI::App& eval) {
  auto na = std::make_shared<NaiveBayesArgs>();
  auto* nbc = train.add_subcommand("naive-bayes", "count the naive Bayes room classifier the EAM can use");
  nbc->add_option("--data", na->data, "the mp3d-rooms folder (*_train.jsonl)")->capture_default_str();
  nbc->add_option("--out", na->out, "the counts file")->capture_default_str();
  nbc->add_option("--procgen-houses", na->procgen_houses, "furnished rooms of the first N procgen-train houses added")
      ->capture_default_str();
  nbc->add_option("--alpha", na->alpha, "Laplace smoothing")->capture_default_str();
  nbc->callback([na] { TrainNaiveBayes(*na); });

  auto ta = std::make_shared<TrainArgs>();
  auto* t = train.add_subcommand("sbert", "pre-train the base sentence encoder on WordNet, fine-tune it on MP3D rooms");
  t->add_option("--data", ta->data, "the mp3d-rooms folder (*_train.jsonl, *_val.jsonl)")->capture_default_str();
  t->add_option("--out", ta->out, "where the models go (base/, rooms/, training_log.txt)")->capture_default_str();
  t->add_option("--pretrain-steps", ta->pretrain_steps, "WordNet pre-training steps")->capture_default_str();
  t->add_option("--seed", ta->seed, "seed")->capture_default_str();
  t->add_flag("--skip-pretrain", ta->skip_pretrain, "fine-tune the base model already in --out");
  t->add_option("--positive-min", ta->finetune.positive_min,
                "a description is a positive when the base model assigns this share of its objects to its room")
      ->capture_default_str();
  t->add_option("--negative-max", ta->finetune.negative_max,
                "a negative gives at most this share of its objects to the anchor's room")
      ->capture_default_str();
  t->add_option("--greedy-max-drop", ta->finetune.greedy_max_drop,
                "share of a room's objects the greedy pass may drop (0: no pass)")
      ->capture_default_str();
  t->add_option("--epochs", ta->finetune.epochs, "fine-tuning epochs (early stopping on val)")->capture_default_str();
  t->add_option("--lr", ta->finetune.lr, "fine-tuning learning rate")->capture_default_str();
  t->add_option("--threads", ta->threads, "libtorch threads")->capture_default_str();
  t->add_option("--procgen-houses", ta->procgen_houses,
                "add the furnished rooms of the first N procgen-train houses to the fine-tuning rooms")
      ->capture_default_str();
  t->callback([ta] { Train(*ta); });

  auto ea = std::make_shared<EvalArgs>();
  auto* e = eval.add_subcommand("sbert", "room classification from object lists: top-1/top-3, per class, confusion");
  e->add_option("DATA", ea->data, "a JSON-lines file of rooms ({\"room\", \"objects\"})")->required();
  e->add_option("--model", ea->model, "a checkpoint directory to evaluate (default: the shipped base and fine-tuned)");
  e->add_option("--train", ea->train, "train split(s) for naive Bayes and majority (default: DATA with _val -> _train)");
  e->add_flag("--json", ea->json, "the same figures as JSON");
  e->callback([ea] { Eval(*ea); });
}

}  // namespace zsn::cli
