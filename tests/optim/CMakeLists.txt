auvplan_test(optim_test LABELS sanitize
  SOURCES benchmark_functions_test.cpp evaluator_test.cpp optimizer_contract_test.cpp firefly_test.cpp
          experiment_test.cpp options_test.cpp ga_pso_test.cpp
  DEPS auvplan_optim)
