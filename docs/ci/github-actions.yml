# Your renderer against the Warpbench references, as four parallel jobs and
# one merge job (GitHub Actions). Copy to .github/workflows/ and adapt the
# lines marked ADAPT. The recipe (shards -> JSON + renders -> merge) is the one
# tests/validation/regress/test_external_renderer.cpp runs
# (ExternalRenderer.ShardsOfAnExternalRunMergeIntoOneReport), with the fake
# renderer in place of yours.
name: conformance
on: [push, pull_request]

jobs:
  shard:
    runs-on: ubuntu-latest
    strategy:
      fail-fast: false            # every shard reports, even when one fails
      matrix:
        shard: [1, 2, 3, 4]       # ADAPT: N jobs; keep "/4" below equal to N
    steps:
      - uses: actions/checkout@v4
      - name: Build warpbench and your renderer
        run: |
          scripts/setup && scripts/build release          # ADAPT: or install a warpbench release
          make -C my-renderer                             # ADAPT
      - name: Run shard ${{ matrix.shard }} of 4
        # Exit code 1 (a case failed) or 2 (a case could not be judged, e.g.
        # the renderer crashed) is kept for the merge job, which decides.
        run: |
          build/release/validation/warpbench regress --suite scenes/suite.json \
            --renderer 'my-renderer/bin/render --spp {spp} --seed {seed} --threads {threads} -o {out} {scene}' \
            --renders 8 --renderer-timeout 600 \
            --shard ${{ matrix.shard }}/4 --json shard-${{ matrix.shard }}/results.json || true
      - uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.shard }}
          path: shard-${{ matrix.shard }}/        # results.json and results.renders/ (images)

  merge:
    needs: shard
    if: always()
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - run: scripts/setup && scripts/build release
      - uses: actions/download-artifact@v4
        with:
          path: shards                            # shards/shard-K/results.json
      - name: One report, one JUnit file, one exit code
        run: |
          build/release/validation/warpbench merge shards/shard-*/results.json \
            --report report --junit junit.xml --json results.json
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: conformance-report
          path: |
            report/
            junit.xml
            results.json
