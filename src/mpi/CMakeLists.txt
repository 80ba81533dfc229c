# mpi: evaluations over the ranks of an MPI job (OpenMPI from Debian, found by FindMPI): the
# session (init and finalize), the messages ranks exchange, rank 0's Scheduler (the rules, no
# MPI) and MpiDispatcher (its transport), and the workers' loop. Depends on exp, io and core; only the cli links it.
add_library(erl2d_mpi STATIC session.cpp message.cpp transport.cpp scheduler.cpp dispatcher.cpp worker.cpp)
target_link_libraries(erl2d_mpi PUBLIC erl2d_exp erl2d_io erl2d_core PRIVATE MPI::MPI_CXX)
erl2d_deterministic(erl2d_mpi)
