# Monte Carlo campaigns (experiments/campaigns/README.md): part of qsddre::experiments.
set_source_files_properties(campaign.cpp TARGET_DIRECTORY qsddre_experiments PROPERTIES COMPILE_DEFINITIONS
  "QSDDRE_CAMPAIGN_DIR=\"${PROJECT_SOURCE_DIR}/experiments/campaigns\"")
target_sources(qsddre_experiments PRIVATE
  campaign.cpp
  campaign_executor.cpp
  campaign_journal.cpp
  campaign_run.cpp
  campaign_summary.cpp
  disturbances.cpp
  random.cpp)
