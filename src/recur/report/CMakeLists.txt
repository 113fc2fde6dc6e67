# The report layer: the sweep's data (journal, summary, merge), the pictures (gnuplot, Graphviz
# as subprocesses) and the HTML page. It uses the scenario layer's types and its simulator.
recur_layer(NAME recur_report
  SOURCES sweep.cpp journal.cpp tools.cpp plots.cpp building.cpp html.cpp check_results.cpp
    pareto_curve.cpp infeasible.cpp robustness_pictures.cpp
  DEPS recur_scenario recur_base
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
