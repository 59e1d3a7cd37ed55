#include <algorithm>

#include "fbv/conditions/certificate.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/shard/shards.hpp"

namespace fbv::shard {

JobInputs load_job_inputs(const ShardJob& job, const std::filesystem::path& job_file, const ModelLoader& load) {
  for (const auto& [file, digest] : job.input_sha256)
    if (sha256_of_file(file) != digest)
      throw InputError({file.string()}, "its SHA-256 is not the one " + job_file.string() +
                                            " was planned with: the file changed since plan-shards; plan again");
  JobInputs in{load(job.model), {}};
  in.gains = load_gains(job.gains, in.robot, {.assume_integral = job.assume_integral});
  std::vector<std::filesystem::path> read, hashed;
  for (const auto& [relative, file] : certified_inputs(in.robot, in.gains, "."))
    read.push_back(std::filesystem::absolute(file).lexically_normal());
  for (const auto& [file, digest] : job.input_sha256) hashed.push_back(file);
  std::sort(read.begin(), read.end());
  std::sort(hashed.begin(), hashed.end());
  if (read != hashed)
    throw InputError({job_file.string(), 0, 0, "field `inputs.sha256`"},
                     "the model and gains now read other files than the job hashes: plan again");
  return in;
}

}  // namespace fbv::shard
