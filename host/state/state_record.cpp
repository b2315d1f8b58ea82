#include "host/state/state_record.hpp"

namespace cohdem {

const char* branch_name(Branch b) {
  switch (b) {
    case Branch::compression: return "compression";
    case Branch::unload: return "unload";
    case Branch::reload: return "reload";
    case Branch::decompression: return "decompression";
    case Branch::path: return "path";
    case Branch::path_unload: return "path_unload";
    case Branch::path_reload: return "path_reload";
    case Branch::probe: return "probe";
    default: return "preparation";
  }
}

Branch branch_of_label(const std::string& label) {
  const std::string word = label.substr(0, label.find(' '));
  for (Branch b : {Branch::compression, Branch::unload, Branch::reload, Branch::decompression, Branch::path,
                   Branch::path_unload, Branch::path_reload, Branch::probe})
    if (word == branch_name(b)) return b;
  return Branch::preparation;
}

}  // namespace cohdem
