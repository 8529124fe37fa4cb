// The registered solvers (each in its own file).
#pragma once

#include "planning/solver.h"

namespace apart {

SolverInfo exact_solver_info();   // exact_solver.cpp: certified optimum by dynamic programming
SolverInfo bnb_solver_info();     // bnb_solver.cpp: Costa 2018 Algorithm 1, plus bounds and dominance
SolverInfo greedy_solver_info();  // greedy_solver.cpp: cheapest feasible step each time
SolverInfo beam_solver_info();    // beam_solver.cpp: the w cheapest partial plans per depth
SolverInfo mwp_solver_info();     // wave_solvers.cpp: Srinivasan & Gadh 2000, multiple wave propagation
SolverInfo pie_solver_info();
SolverInfo genetic_solver_info(); // genetic_solver.cpp: Giri 2019, genetic algorithm over contact-graph edge cuts     // wave_solvers.cpp: Srinivasan & Gadh 2000, priority intersection events

}  // namespace apart
