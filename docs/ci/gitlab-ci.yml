# Your renderer against the Warpbench references, as parallel GitLab jobs
# (parallel: N gives CI_NODE_INDEX = 1..N and CI_NODE_TOTAL = N, exactly
# warpbench's --shard K/N) and one merge job. Include or copy into
# .gitlab-ci.yml and adapt the lines marked ADAPT. The same recipe runs in
# tests/validation/regress/test_external_renderer.cpp
# (ExternalRenderer.ShardsOfAnExternalRunMergeIntoOneReport).
stages: [conformance, report]

.warpbench: &warpbench
  image: debian:12
  before_script:
    - scripts/setup && scripts/build release             # ADAPT: or a prebuilt warpbench
    - make -C my-renderer                                # ADAPT

conformance:
  <<: *warpbench
  stage: conformance
  parallel: 4                                            # ADAPT: N jobs
  script:
    # 1 (failed) and 2 (could not be judged) are decided by the merge job.
    - build/release/validation/warpbench regress --suite scenes/suite.json
        --renderer 'my-renderer/bin/render --spp {spp} --seed {seed} --threads {threads} -o {out} {scene}'
        --renders 8 --renderer-timeout 600
        --shard ${CI_NODE_INDEX}/${CI_NODE_TOTAL} --json shards/${CI_NODE_INDEX}/results.json || true
  artifacts:
    when: always
    paths: [shards/]                                     # results.json + results.renders/

report:
  <<: *warpbench
  stage: report
  needs: [conformance]
  when: always
  script:
    - build/release/validation/warpbench merge shards/*/results.json
        --report report --junit junit.xml --json results.json
  artifacts:
    when: always
    paths: [report/, junit.xml, results.json]
    reports:
      junit: junit.xml
