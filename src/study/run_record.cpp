#include "study/run_record.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/input_file.h"
#include "report/output_file.h"
#include "report/run_folder.h"

namespace ridersim::study {

nlohmann::json RunRecord::toJson() const {
  return {{"index", index},     {"id", id},           {"fingerprint", fingerprint}, {"status", statusName()},
          {"message", message}, {"summary", summary}, {"wall_time_s", wallTime}};
}

RunRecord RunRecord::fromJson(const nlohmann::json& j) {
  try {
    RunRecord r;
    r.index = j.at("index").get<int>();
    r.id = j.at("id").get<std::string>();
    r.fingerprint = j.at("fingerprint").get<std::string>();
    const std::string status = j.at("status").get<std::string>();
    if (const std::optional<RunFailure> failure = parseName<RunFailure>(status)) r.failure = *failure;
    else if (const std::optional<sim::RunStatus> s = parseName<sim::RunStatus>(status)) r.status = *s;
    else throw std::runtime_error("not a run record: unknown status '" + status + "'");
    r.message = j.at("message").get<std::string>();
    r.summary = j.at("summary");
    r.wallTime = j.at("wall_time_s").get<double>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a run record: ") + e.what());
  }
}

void ResultStore::create() const { report::createWritableFolder(folder_, "--out"); }

std::string ResultStore::path(const std::string& id) const { return folder_ + "/" + id + ".json"; }

std::optional<RunRecord> ResultStore::load(const std::string& id, const std::string& fingerprint) const {
  // A result that is not a regular file of a sane size (a device, a pipe, a loop of links) is treated
  // as damaged, like one that does not parse: the run is done again.
  if (!inputFileProblem(path(id), kMaxYamlBytes, "a result file").empty()) return std::nullopt;
  try {
    RunRecord r = RunRecord::fromJson(nlohmann::json::parse(readInputFile(path(id), kMaxYamlBytes, "a result file")));
    if (r.id != id || r.fingerprint != fingerprint) return std::nullopt;
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // damaged: the run is simply done again
  }
}

void ResultStore::save(const RunRecord& record) const {
  report::writeFileAtomically(path(record.id), record.toJson().dump() + "\n");
}

}  // namespace ridersim::study
