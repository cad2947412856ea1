# The campaigns of refueling approaches (examples/campaign, issue 14): a small campaign on a local
# Dask cluster, a worker and then the whole command killed, resumed; and one on a running cluster
# (check_campaign.py). The unit tests of the campaign package are pytest's (tests/run.sh).
add_test(NAME campaign.kill_and_resume
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_campaign.py $<TARGET_FILE:sim_refueling>)
# COST: ctest -j starts it first, and the short tests run beside it (it mostly waits for its cluster).
set_tests_properties(campaign.kill_and_resume PROPERTIES TIMEOUT 240 LABELS campaign COST 1000)
