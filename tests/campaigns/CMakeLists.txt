# scripts/campaign.sh: its argument handling (everywhere), and a campaign
# flown on a single-node Slurm started by the test and on GNU parallel, whose
# merged files must equal an unsharded run's (needs root and the packages
# slurm-wlm, munge, parallel: skipped without them, a failure under CI).
# Not under the sanitizers: the scripts and Slurm are what is tested, and
# monte_carlo's shard, resume and merge paths run under ASan in test_monte_carlo_cli.
if(TARGET monte_carlo)
  add_test(NAME campaign_script_arguments
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_script_arguments.sh
      $<TARGET_FILE:monte_carlo> ${PROJECT_SOURCE_DIR}/scripts/campaign.sh)
  if(NOT QSDDRE_SANITIZE)
    add_test(NAME campaign_engines
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_engines.sh
        $<TARGET_FILE:monte_carlo> ${PROJECT_SOURCE_DIR}/scripts/campaign.sh)
    set_tests_properties(campaign_engines PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  endif()
endif()
