auvplan_module(optim
  SOURCES algorithm_options.cpp benchmark_functions.cpp evaluator.cpp experiment.cpp firefly.cpp ga.cpp
          optimizer.cpp pso.cpp
  DEPS auvplan_core)
