// SPDX-License-Identifier: MIT
// The paper's Tables 2 and 4, embedded so `auvplan bench` needs no data files at run time. Must
// stay byte-identical to data/liu2015-tables-2-4.csv (tests/report/bench_results_test.cpp checks
// it).
#include <string_view>

namespace auvplan::results::detail {

extern const std::string_view kPaperTablesCsv;
const std::string_view kPaperTablesCsv =
    R"csv(# Liu, Zhao, Gao, Liu (2015), Tables 2 (small ranges, Table 1) and 4 (wide ranges, Table 3), transcribed from
# the paper's text. D=30, population 40, 60,000 evaluations, 30 runs. Values as printed, in plain E notation
# ("00E+00" in the paper is written 0). zero_runs is the paper's "0" times row.
# Internal inconsistencies in the paper itself, kept as printed: small Rosenbrock AMFA has 21 zero runs out of
# 30 with mean 2.38E-06 but STD 4.34E-07 (too small for that mean); wide Zakharov AMFA has mean 1.5E-322 with
# STD 0 and only 5 zero runs; small Rastrigin FA has STD 1.70E-04 with mean 9.81E-06 (impossible for 30
# non-negative values: the largest possible STD is about 5.4E-05). Table 3 prints Ackley's wide range as [-23.768, 23.768] (usually 32.768).
table,range_set,function,lower,upper,term,AMFA,FA,PSO,GA
2,small,sphere,-5.12,5.12,best,0,5.20E-09,5.05E-41,9.64E-07
2,small,sphere,-5.12,5.12,mean,5.58E-13,2.76E-06,1.75E-36,4.91E-06
2,small,sphere,-5.12,5.12,std,1.73E-12,3.58E-06,9.19E-36,4.56E-06
2,small,sphere,-5.12,5.12,zero_runs,22,0,0,0
2,small,rosenbrock,-2.048,2.048,best,0,3.66E-07,1.27E-02,7.8507
2,small,rosenbrock,-2.048,2.048,mean,2.38E-06,6.70E-05,2.17E-01,51.3280
2,small,rosenbrock,-2.048,2.048,std,4.34E-07,1.07E-04,0.75,29.7729
2,small,rosenbrock,-2.048,2.048,zero_runs,21,0,0,0
2,small,rastrigin,-5.12,5.12,best,0,1.98E-07,1.00,43.78
2,small,rastrigin,-5.12,5.12,mean,0,9.81E-06,4.88,58.04
2,small,rastrigin,-5.12,5.12,std,0,1.70E-04,2.24,8.28
2,small,rastrigin,-5.12,5.12,zero_runs,30,0,0,0
2,small,griewank,-8,8,best,0,1.35E-10,0,1.14E-07
2,small,griewank,-8,8,mean,3.20E-11,5.36E-07,5.6E-03,2.30E-02
2,small,griewank,-8,8,std,1.12E-10,8.51E-07,8.3E-03,4.40E-02
2,small,griewank,-8,8,zero_runs,26,0,7,0
2,small,ackley,-2.768,2.768,best,0,3.16E-05,1.42E-14,1.34E+00
2,small,ackley,-2.768,2.768,mean,1.75E-07,3.12E-04,3.02E-01,2.34E+00
2,small,ackley,-2.768,2.768,std,7.23E-07,2.69E-04,5.68E-01,3.71E-01
2,small,ackley,-2.768,2.768,zero_runs,21,0,0,0
2,small,zakharov,-5,10,best,0,1.7E-07,4.6E-06,9.8E+01
2,small,zakharov,-5,10,mean,1.6E-06,2.4E-03,6.7E-05,1.8E+02
2,small,zakharov,-5,10,std,9.0E-06,3.8E-03,6.8E-05,4.6E+01
2,small,zakharov,-5,10,zero_runs,4,0,0,0
4,wide,sphere,-100,100,best,0,5.87E-09,5.23E-39,3.42E-04
4,wide,sphere,-100,100,mean,0,4.00E-03,8.73E-35,1.71E-03
4,wide,sphere,-100,100,std,0,2.15E-02,2.16E-34,1.52E-03
4,wide,sphere,-100,100,zero_runs,30,0,0,0
4,wide,rosenbrock,-100,100,best,0,5.95E-07,2.58E-02,2.88E+00
4,wide,rosenbrock,-100,100,mean,0,6.00E+04,8.61E-01,7.67E+01
4,wide,rosenbrock,-100,100,std,0,3.28E+05,1.46E+00,4.98E+01
4,wide,rosenbrock,-100,100,zero_runs,30,0,0,0
4,wide,rastrigin,-100,100,best,0,6.11E-05,2.98E+00,1.99E+01
4,wide,rastrigin,-100,100,mean,0,8.13E+01,6.40E+00,6.08E+01
4,wide,rastrigin,-100,100,std,0,2.54E+02,2.38E+00,3.15E+01
4,wide,rastrigin,-100,100,zero_runs,30,0,0,0
4,wide,griewank,-600,600,best,0,4.05E+02,0,4.85E-04
4,wide,griewank,-600,600,mean,0,5.72E+02,2.30E-02,5.45E-02
4,wide,griewank,-600,600,std,0,5.52E+01,2.85E-02,5.30E-02
4,wide,griewank,-600,600,zero_runs,30,0,2,0
4,wide,ackley,-23.768,23.768,best,0,3.57E-05,2.13E-14,4.10E-03
4,wide,ackley,-23.768,23.768,mean,0,2.30E-03,1.63E+00,7.7E-03
4,wide,ackley,-23.768,23.768,std,0,4.40E-03,1.12E+00,3.1E-03
4,wide,ackley,-23.768,23.768,zero_runs,30,0,0,0
4,wide,zakharov,-50,100,best,0,2.0E-06,4.8E+01,1.5E+04
4,wide,zakharov,-50,100,mean,1.5E-322,1.5E-01,3.3E+02,3.0E+04
4,wide,zakharov,-50,100,std,0,7.6E-01,2.8E+02,6.2E+03
4,wide,zakharov,-50,100,zero_runs,5,0,0,0
)csv";

}  // namespace auvplan::results::detail
