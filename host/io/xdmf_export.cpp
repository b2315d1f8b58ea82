#include "host/io/xdmf_export.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <vector>

#include "host/io/file_errors.hpp"
#include "host/io/run_file.hpp"
#include "host/io/text_output.hpp"

namespace cohdem {
namespace {

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Writes the DataItems of one state: each a reference `RUN:/states/NNNNN/GROUP/NAME` into the
// run file, through the run file's own paths (the documented ones), whatever file holds the group.
class StateItems {
 public:
  StateItems(std::FILE* f, const std::string& run, int index)
      : f_(f), group_(fmt::format("{}:/states/{:05d}", run, index)) {}

  // A double column of `rows` values.
  void column(const char* dataset, int rows, const char* indent) const {
    fmt::print(f_,
               "{}<DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}/{}</DataItem>\n",
               indent, rows, group_, dataset);
  }
  void int_column(const char* dataset, int rows, const char* type, int precision, const char* indent) const {
    fmt::print(f_, "{}<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}/{}</DataItem>\n",
               indent, rows, type, precision, group_, dataset);
  }
  // `factor` times a double column. A Function of its own for each: VTK's XDMF 2 reader
  // evaluates scalar products inside a JOIN wrongly (it applies every factor to the first
  // operand), so a JOIN only ever gathers plain arrays or such Functions.
  void scaled(const char* dataset, double factor, int rows, const char* indent) const {
    fmt::print(f_, "{}<DataItem ItemType=\"Function\" Function=\"$0 * {:.17g}\" Dimensions=\"{}\">\n", indent, factor,
               rows);
    column(dataset, rows, (std::string(indent) + " ").c_str());
    fmt::print(f_, "{}</DataItem>\n", indent);
  }
  // x, y, z of the disks: r = (L1 sx, L2 sy, 0).
  void positions(const double length[2], int n) const {
    fmt::print(f_, "      <Geometry GeometryType=\"X_Y_Z\">\n");
    scaled("particles/sx", length[0], n, "       ");
    scaled("particles/sy", length[1], n, "       ");
    scaled("particles/sy", 0.0, n, "       ");
    fmt::print(f_, "      </Geometry>\n");
  }
  void scalar(const char* name, const char* center, const char* dataset, double factor, int rows) const {
    fmt::print(f_, "      <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"{}\">\n", name, center);
    if (factor == 1.0)
      column(dataset, rows, "       ");
    else
      scaled(dataset, factor, rows, "       ");
    fmt::print(f_, "      </Attribute>\n");
  }
  // A 3-vector (x, y, 0) of two double columns, the form ParaView's glyphs orient by.
  void vector(const char* name, const char* x, const char* y, int n) const {
    fmt::print(f_, "      <Attribute Name=\"{}\" AttributeType=\"Vector\" Center=\"Node\">\n", name);
    fmt::print(f_, "       <DataItem ItemType=\"Function\" Function=\"JOIN($0, $1, $2)\" Dimensions=\"{} 3\">\n", n);
    column(x, n, "        ");
    column(y, n, "        ");
    scaled(x, 0.0, n, "        ");
    fmt::print(f_, "       </DataItem>\n      </Attribute>\n");
  }

 private:
  std::FILE* f_;
  std::string group_;
};

// What the XDMF file says of a state itself; the arrays stay in the run file.
struct StateShape {
  double time = 0;
  std::string label;
  double length[2] = {1, 1};
  int disks = 0, pairs = 0;
};

StateShape shape_of(const StateRecord& r) {
  if (is_sheared(r.state.cell))
    throw InputFileError("state " + r.label + " has a sheared cell (tilt " + std::to_string(r.state.cell.tilt) +
                         "): the XDMF export lays states out in a rectangle and does not export sheared ones yet");
  return {r.state.time,
          r.label,
          {r.state.cell.length[0], r.state.cell.length[1]},
          r.state.particles.size(),
          r.state.contacts.size()};
}

// Each grid carries its state's time: the two temporal collections step together.
void open_grid(std::FILE* f, const char* name, int k, const StateShape& r) {
  fmt::print(f, "   <Grid Name=\"{} {:05d}\" GridType=\"Uniform\">\n", name, k);
  fmt::print(f, "    <Time Value=\"{:.17g}\"/>\n", r.time);
  fmt::print(f, "    <Information Name=\"label\" Value=\"{}\"/>\n", xml_escaped(r.label));
}

void write_disks(std::FILE* f, const StateItems& items, int k, const StateShape& r) {
  const int n = r.disks;
  open_grid(f, "disks", k, r);
  fmt::print(f, "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n", n);
  items.positions(r.length, n);
  items.scalar("radius", "Node", "particles/diameter", 0.5, n);
  items.vector("velocity", "particles/vx", "particles/vy", n);
  items.vector("force", "particles/fx", "particles/fy", n);
  items.scalar("omega", "Node", "particles/omega", 1.0, n);
  items.scalar("torque", "Node", "particles/torque", 1.0, n);
  items.scalar("mass", "Node", "particles/mass", 1.0, n);
  fmt::print(f, "   </Grid>\n");
}

// The interacting pairs as segments between the disks' centres (the same points as the disks).
void write_contacts(std::FILE* f, const StateItems& items, int k, const StateShape& r) {
  const int n = r.disks, m = r.pairs;
  open_grid(f, "contacts", k, r);
  if (m == 0) {
    // No pair (the fluid): the datasets are empty, which the reader cannot open, so the grid
    // has no cells and no DataItem. It is still there, so that this time step shows no contacts
    // rather than those of the state before.
    fmt::print(f, "      <Topology TopologyType=\"Polyline\" NumberOfElements=\"0\" NodesPerElement=\"2\"/>\n");
    items.positions(r.length, n);
    fmt::print(f, "   </Grid>\n");
    return;
  }
  fmt::print(f, "      <Topology TopologyType=\"Polyline\" NumberOfElements=\"{}\" NodesPerElement=\"2\">\n", m);
  fmt::print(f, "       <DataItem ItemType=\"Function\" Function=\"JOIN($0, $1)\" Dimensions=\"{} 2\">\n", m);
  items.int_column("contacts/i", m, "Int", 4, "        ");
  items.int_column("contacts/j", m, "Int", 4, "        ");
  fmt::print(f, "       </DataItem>\n      </Topology>\n");
  items.positions(r.length, n);
  items.scalar("F_N", "Cell", "contacts/normal_force", 1.0, m);
  items.scalar("F_T", "Cell", "contacts/tangential_force", 1.0, m);
  items.scalar("Gamma", "Cell", "contacts/rolling_moment", 1.0, m);
  fmt::print(f, "      <Attribute Name=\"state\" AttributeType=\"Scalar\" Center=\"Cell\">\n");
  items.int_column("contacts/state", m, "UChar", 1, "       ");
  fmt::print(f, "      </Attribute>\n   </Grid>\n");
}

}  // namespace

void write_xdmf(const std::string& run_path, const std::string& xdmf_path) {
  namespace fs = std::filesystem;
  const int states = RunFile::state_count(run_path);
  std::error_code ec;
  fs::path folder = fs::absolute(xdmf_path, ec).parent_path();
  fs::path run = fs::relative(fs::absolute(run_path, ec), folder, ec);
  if (ec || run.empty()) run = fs::absolute(run_path);
  const std::string run_name = xml_escaped(run.generic_string());

  std::vector<StateShape> records;
  for (int k = 0; k < states; ++k) records.push_back(shape_of(RunFile::read_state(run_path, k)));

  TextOutput(xdmf_path).write([&](std::FILE* f) {
    fmt::print(f,
               "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n <Domain>\n");
    // Two temporal collections, the disks and the contacts: two blocks of fixed names in ParaView
    // at every time step (one spatial collection per step would rename them from step to step).
    fmt::print(f, "  <Grid Name=\"disks\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
    for (int k = 0; k < states; ++k) write_disks(f, StateItems(f, run_name, k), k, records[k]);
    fmt::print(f, "  </Grid>\n  <Grid Name=\"contacts\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
    for (int k = 0; k < states; ++k) write_contacts(f, StateItems(f, run_name, k), k, records[k]);
    fmt::print(f, "  </Grid>\n </Domain>\n</Xdmf>\n");
  });
}

}  // namespace cohdem
