# Experiments: the registry of learning domains (krk, grid, taxi), their trainers and
# evaluators, stored policies, the KRK strategies by name, and the analysis every command and
# the report share. Between the domains, learner, tablebase and store below and app/ above.
add_library(rookie_experiments STATIC analysis.cpp registry.cpp krk_task.cpp small_task.cpp training.cpp training_json.cpp
  evaluation_json.cpp
  evaluation.cpp evaluation_text.cpp explain.cpp probe.cpp probe_json.cpp probe_text.cpp rspace.cpp rspace_ablation.cpp rspace_diagnosis.cpp rspace_front.cpp rspace_text.cpp rspace_refine.cpp rspace_scratch.cpp rspace_scratch_text.cpp self_play.cpp self_play_text.cpp report_scratch.cpp report_self_play.cpp
  policies.cpp strategies.cpp tablebase_source.cpp domain_docs.cpp report.cpp report_writer.cpp report_krk.cpp report_sizes.cpp report_baselines.cpp
  report_ladder.cpp report_compare.cpp report_grid.cpp report_taxi.cpp sweep.cpp ladder.cpp demo.cpp demo_summary.cpp dqn_baseline.cpp)
add_library(rookie::experiments ALIAS rookie_experiments)
target_include_directories(rookie_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rookie_experiments PUBLIC rookie::board rookie::tablebase rookie::store
                                                rookie::krk rookie::grid rookie::taxi
                                                rookie::learner rookie::plot fmt::fmt nlohmann_json::nlohmann_json
                                         PRIVATE rookie::gaviota rookie::warnings)
