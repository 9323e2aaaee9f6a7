#pragma once
// Particle output: every swarm field of a frame into an HDF5 group /frames/step_NNNNNN (time and step attributes),
// an XDMF index beside it for ParaView rewritten atomically after each frame, the file flushed after each frame, and
// the root attribute complete = 1 only when the run ends cleanly.
#include <string>
#include <vector>
#include <petscviewer.h>
#include "mcsph/sim.hpp"

namespace mcsph {
struct SwarmWriter {
  PetscViewer            viewer = nullptr;
  std::string            path, xdmf;
  PetscInt               interval = 0, last_step = -1;
  std::vector<PetscInt>  steps, counts;
  std::vector<PetscReal> times;
};
// continue_from >= 0 (a restarted run): an existing FILE is continued, its frames from that step on (written after
// the checkpoint) removed and its complete flag cleared; otherwise FILE is created anew.
PetscErrorCode SwarmWriterCreate(Sim sim, const char path[], PetscInt interval, PetscInt continue_from,
                                 SwarmWriter **w);
PetscErrorCode SwarmWriterWrite(Sim sim, SwarmWriter *w, PetscInt step, PetscReal t);
PetscErrorCode SwarmWriterClose(SwarmWriter **w, PetscBool complete);
} // namespace mcsph

namespace mcsph {
// An ASCII output (a monitor table, the metrics): stdout, or FILE written as FILE.tmp and renamed to FILE when it is
// closed, so that FILE never holds a half-written table. spec is the option's value: empty, "ascii" or
// "ascii:FILE" (PETSc's viewer syntax).
struct AsciiOutput {
  PetscViewer viewer = nullptr;
  std::string path; // empty: stdout
  PetscBool   need_header = PETSC_TRUE;
};
// With continue_below (a restarted run), the table of the run it continues (FILE.tmp left by a killed run, else
// FILE) is copied first: its comment lines and the rows whose first column is below *continue_below, so that the
// table goes on from the checkpoint.
PetscErrorCode AsciiOutputOpen(MPI_Comm comm, const char option[], const char spec[], const PetscReal *continue_below,
                               AsciiOutput *out);
// keep: rename FILE.tmp to FILE; otherwise remove FILE.tmp (an output that was not completed).
PetscErrorCode AsciiOutputClose(MPI_Comm comm, AsciiOutput *out, PetscBool keep);
} // namespace mcsph
