// CLP's dual simplex, run so that an abort inside it does not end the process.
//
// Debian's CLP keeps its internal assertions. On an LP it has lost numerically (seen on badly
// scaled planted systems of bench/stress: dual errors of 1e9 and more, then
// `ClpSimplex::checkBothSolutions(): Assertion dualTolerance_ < 1.0e10 failed`) it calls
// abort(), which would take the whole search, its threads and its answer with it. Every LP of
// the solver is a heuristic for multipliers (bounds come from SafeBound, emptiness from a
// checked Farkas ray), so an LP that gives nothing is always sound: guarded_dual turns such an
// abort into "this LP gave nothing" for the caller, who must then discard the ClpSimplex (its
// state is whatever CLP left when it gave up).
#pragma once

class ClpSimplex;

namespace allgrasp {

// lp.dual(values_pass, start_finish_options); false when CLP aborted on this thread during the
// call. The first call installs a SIGABRT handler that returns to the innermost guarded call of
// the aborting thread and otherwise hands the signal to the handler that was there before (the
// default one: the process ends as abort() would end it).
bool guarded_dual(ClpSimplex& lp, int values_pass, int start_finish_options);

// How many aborts guarded_dual has turned into failed LPs in this process (all threads).
long contained_simplex_aborts();

// False in builds with AddressSanitizer or ThreadSanitizer: a sanitizer's report ends the
// program through abort(), which the handler would turn into a failed LP, hiding the report;
// there guarded_dual is plain lp.dual().
bool simplex_aborts_are_contained();

}  // namespace allgrasp
