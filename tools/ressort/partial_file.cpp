#include "partial_file.hpp"

#include <stdexcept>
#include <utility>

namespace ressort::cli {

PartialFile::PartialFile(std::filesystem::path path)
    : path_(std::move(path)), partial_(path_.string() + ".partial") {
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot create " + partial_.string());
}

void PartialFile::commit() {
  out_.close();
  // close() sets failbit if the final flush fails; any earlier failed write left it set too.
  if (!out_) throw std::runtime_error("cannot write " + partial_.string());
  std::filesystem::rename(partial_, path_);
}

}  // namespace ressort::cli
