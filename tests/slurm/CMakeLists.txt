# A real single-node Slurm cluster (tools/slurm/cluster.sh) runs job arrays; a failed task is found
# from its missing .done marker and resubmitted alone. Needs root and Debian's slurmctld, slurmd,
# slurm-client and munge (tools/setup.sh installs them); FAILS, never skips, when they are absent.
# The script has its own 120 s watchdog that still stops the daemons; TIMEOUT is the backstop.
# RESOURCE_LOCK: one cluster at a time from this suite (ports 6817/6818 are tried first).
add_test(NAME Slurm.SingleNodeClusterRunsAJobArray
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_test.sh)
set_tests_properties(Slurm.SingleNodeClusterRunsAJobArray PROPERTIES
  TIMEOUT 300
  RESOURCE_LOCK faultline_slurm_cluster
  LABELS slurm)

# The smoke campaign as a 4-shard job array (tools/slurm/submit.sh, campaign.sbatch), merged and
# compared with a one-process run; a failed shard is found and resubmitted alone. Same needs as above
# plus jq; its own watchdog (170 s) still stops the daemons.
if(TRUE)
  add_test(NAME Slurm.CampaignShardsMergeAndResubmitOnlyTheFailedShard
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.sh $<TARGET_FILE:faultline>)
  set_tests_properties(Slurm.CampaignShardsMergeAndResubmitOnlyTheFailedShard PROPERTIES
    TIMEOUT 300
    RESOURCE_LOCK faultline_slurm_cluster
    LABELS slurm)
endif()
