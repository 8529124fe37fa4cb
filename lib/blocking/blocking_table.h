// The compiled blocking table: for every part and every direction cell, the parts that block
// it, globally (translation to infinity) and locally (infinitesimal motion: contacts only). Every
// solver sees the assembly through these queries only.
//
// A cell is either a cell of the direction arrangement (continuous directions) or one direction
// of a finite set (axes, the 26 of a cube, a user list). Both engines fill the same table: the
// cone engine (convex pieces, Minkowski cones, build_cone_table) and the mesh engine (straight
// from the triangles, for finite direction sets, build_mesh_table); they share no code.
//
// Threaded annotations: a screw S threaded into T blocks T in every direction, locally and
// globally, while S is present (Srinivasan & Gadh 2000: T's accessibility is empty until S is
// removed); S itself leaves as the geometry allows (along its axis). Without annotations geometry
// alone decides, as in Costa 2018.
#pragma once

#include "blocking/direction_cells.h"
#include "blocking/part_set.h"

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace apart {

enum class Scope { global = 0, local = 1 };

class BlockingTable {
 public:
  BlockingTable(std::vector<std::string> part_names, std::vector<DirectionCell> cells, bool continuous);
  // At most the bytes a table of that size holds: its cells (direction, index of their graph),
  // `graphs` distinct blocking graphs (a row index per part and scope) and `rows` distinct rows
  // (each as bits at most; unknown: every row of every graph distinct).
  static double bytes_for(size_t parts, size_t cells, size_t graphs, size_t rows = 0);
  // The bytes this table holds (what it has allocated for them; never falls as it is filled).
  double bytes() const;

  size_t part_count() const { return names_.size(); }
  size_t cell_count() const { return cells_.size(); }
  const std::vector<std::string>& part_names() const { return names_; }
  const std::vector<DirectionCell>& cells() const { return cells_; }
  bool continuous() const { return continuous_; }  // cells of the whole sphere, or a finite set
  // Which continuous cell bounds which (empty for a finite direction set, or where unknown):
  // what NDBG regions are made of (precedence/ndbg_regions.h).
  const std::vector<CellIncidence>& incidences() const { return incidences_; }
  void set_incidences(std::vector<CellIncidence> incidences) { incidences_ = std::move(incidences); }

  // Parts that block `part` moving along the cell's directions.
  PartSet blockers(size_t part, size_t cell, Scope scope) const;
  bool blocks(size_t blocker, size_t part, size_t cell, Scope scope) const;
  void add_blocker(size_t part, size_t cell, Scope scope, size_t blocker);
  void remove_blocker(size_t part, size_t cell, Scope scope, size_t blocker);  // an annotation's release
  // In every cell at once (an annotation that holds everywhere): each stored graph changes once.
  void add_blocker_everywhere(size_t part, Scope scope, size_t blocker);
  // Whether some part of `set` blocks `part` along the cell: no copy.
  bool blocked_by_any(size_t part, size_t cell, Scope scope, const PartSet& set) const;
  // Calls visit(blocker) for each part that blocks `part` along the cell, in increasing order:
  // no set of every part is made (10^5 parts: a bit set is 12.5 kB a query).
  template <class Visit>
  void for_each_blocker(size_t part, size_t cell, Scope scope, Visit&& visit) const {
    const StoredRow& r = row(part, cell, scope);
    if (r.listed) {
      for (const uint32_t *b = lists_.data() + r.at, *end = b + r.size; b != end; ++b) visit(static_cast<size_t>(*b));
      return;
    }
    for (size_t w = 0; w < words_; ++w)
      for (uint64_t bits = dense_[r.at + w]; bits; bits &= bits - 1) visit(w * 64 + static_cast<size_t>(__builtin_ctzll(bits)));
  }
  size_t blocker_count(size_t part, size_t cell, Scope scope) const;

  // A cell's whole blocking graph at once, as the engines build it: `rows` holds the global row
  // of every part, then the local ones, row_words() 64-bit words a row (bit b of a part's row:
  // b blocks it). A graph another cell already has is shared, not stored again.
  void set_cell(size_t cell, const uint64_t* rows);
  size_t row_words() const { return words_; }
  // The same from lists: rows[r] the blockers of row r (global rows, then local ones), each in
  // increasing order. What the mesh engine gives at 10^5 parts, where a graph as bits would be
  // 2.5 GB.
  void set_cell(size_t cell, const std::vector<std::vector<uint32_t>>& rows);
  // Distinct blocking graphs stored (cells with one graph share it; add_blocker on a shared
  // graph copies it first).
  size_t graph_count() const { return users_.size() - free_.size(); }
  // Distinct rows stored (a part's blockers in one scope; graphs share them).
  size_t row_count() const { return row_hashes_.size(); }

  // Cells in which `part` can leave the parts in `remaining` (which need not contain it).
  std::vector<size_t> removable(size_t part, const PartSet& remaining, Scope scope = Scope::global) const;
  // Cells in which the parts `subset` can leave the rest of `remaining` together.
  std::vector<size_t> separable(const PartSet& subset, const PartSet& remaining, Scope scope = Scope::global) const;

  // Continuous cells: the blocking graphs at a few directions of their own (the cube's, the CAD
  // directions), from the same cones by the same fill, one cell per direction; null otherwise.
  // What a verdict over all cells is cross-checked on (blocking/certify.h).
  const std::shared_ptr<const BlockingTable>& probes() const { return probes_; }
  void set_probes(std::shared_ptr<const BlockingTable> probes) { probes_ = std::move(probes); }

  // Same parts, cells, incidences and blockers (however the graphs are shared; probes aside).
  friend bool operator==(const BlockingTable& a, const BlockingTable& b);

 private:
  std::vector<std::string> names_;
  std::vector<DirectionCell> cells_;
  bool continuous_;
  std::vector<CellIncidence> incidences_;
  std::shared_ptr<const BlockingTable> probes_;
  // Sparse in cells: each cell points to one stored graph, shared by every cell with that graph,
  // so memory follows the distinct blocking situations, not the cells (issue 15). Sparse in
  // rows too: a graph is the indices of its rows (the global row of every part, then the local
  // ones), and each distinct row (words_ words) is stored once, shared by every graph that has
  // it. Neighbouring cells differ in a few rows: a cube grid of 512 parts has as many distinct
  // graphs as cells (62,114), 64 KiB each as bits, but few distinct rows. Rows are immutable
  // once stored (a change stores the changed row). Graph 0 and row 0 start empty.
  // A row is kept as bits (words_ words in dense_) or, where it has fewer than 2 words_
  // blockers, as their indices in increasing order (in lists_): never larger than its bits, and
  // a 10^5-part grid's rows of a few dozen blockers take 4 bytes a blocker, not 12.5 kB. Which
  // of the two follows from the row alone, so equal rows are stored alike and found by hash.
  struct StoredRow {
    uint64_t at;    // first word in dense_, or first index in lists_
    uint32_t size;  // words_, or the number of indices
    bool listed;
  };
  size_t words_ = 1, graph_rows_ = 2;
  std::vector<uint32_t> cell_graph_;
  std::vector<uint32_t> users_;            // cells per stored graph (0: a free slot)
  std::vector<uint32_t> free_;             // free slots
  uint32_t new_graph();
  std::vector<uint32_t> graphs_;           // graph_rows_ row indices a graph
  std::unordered_multimap<uint64_t, uint32_t> by_hash_;  // set_cell's look-up; may hold stale entries
  std::vector<StoredRow> rows_;
  std::vector<uint64_t> dense_;
  std::vector<uint32_t> lists_;
  std::vector<uint64_t> row_hashes_;       // per row
  std::vector<uint32_t> row_slots_;        // open addressing over row_hashes_ (UINT32_MAX: empty)
  // The index of that row, stored first if new: from its bits, or from its blockers in order.
  uint32_t store_row(const uint64_t* words);
  uint32_t store_row(const uint32_t* blockers, size_t count);
  uint32_t store_found(uint64_t hash, bool listed, const void* data, size_t size);
  bool row_equals(uint32_t r, bool listed, const void* data, size_t size) const;
  std::vector<uint32_t> row_blockers(const StoredRow& r) const;
  void set_cell_rows(size_t cell, const std::vector<uint32_t>& indices);
  uint32_t* writable(size_t cell);  // the cell's graph, copied first where shared
  void change_row(size_t part, size_t cell, Scope scope, size_t blocker, bool set);
  const uint32_t* graph(size_t cell) const { return graphs_.data() + cell_graph_[cell] * graph_rows_; }
  const StoredRow& row(size_t part, size_t cell, Scope scope) const {
    return rows_[graph(cell)[static_cast<size_t>(scope) * names_.size() + part]];
  }
};

// Throws LimitError, with the estimate, when a table of that size would pass `limit_bytes`
// (0: no limit). Called by the engines before they allocate (with the graphs they know of: at
// least one) and as they add graphs.
void require_table_fits(size_t parts, size_t cells, size_t graphs, double limit_bytes, const std::string& where, size_t rows = 0);
// The same for a table as it is being filled, on the bytes it holds.
void require_table_fits(const BlockingTable& table, double limit_bytes, const std::string& where);
// The default memory limit: three quarters of the machine's physical memory.
double default_memory_limit_bytes();

}  // namespace apart
