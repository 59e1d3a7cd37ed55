# One certification as a GitHub Actions matrix (docs/scale-out.md): a plan job builds fbverify
# and writes the job files, one matrix job per shard runs it and uploads its part, and a merge job
# assembles the certificate and replays it. Copy to .github/workflows/ in the repository holding
# the model and gains, with fbverify as a submodule at tools/fbverify.
name: fbverify-shards
on: [workflow_dispatch]

env:
  SHARDS: 8
  GAINS: my-gains.yaml
  PLAN_OPTIONS: --max-boxes 2000000

jobs:
  plan:
    runs-on: ubuntu-latest
    container: debian:12
    outputs:
      shards: ${{ steps.plan.outputs.shards }}
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git ca-certificates
      - uses: actions/checkout@v4
        with: { submodules: true }
      - id: plan
        run: |
          fbverify=$(bash tools/fbverify/scripts/ci-gate.sh install "$RUNNER_TEMP/build")
          mkdir -p bin && cp "$fbverify" bin/
          # $PLAN_OPTIONS unquoted: split into options.
          bin/fbverify plan-shards "$GAINS" --shards "$SHARDS" --pieces $((4 * SHARDS)) $PLAN_OPTIONS --out jobs
          echo "shards=$(seq -s, 0 $((SHARDS - 1)) | sed 's/.*/[&]/')" >>"$GITHUB_OUTPUT"
      - uses: actions/upload-artifact@v4
        with: { name: plan, path: "bin/\njobs/" }

  shard:
    needs: plan
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      matrix:
        shard: ${{ fromJSON(needs.plan.outputs.shards) }}
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git ca-certificates
      - uses: actions/checkout@v4
        with: { submodules: true }
      - uses: actions/download-artifact@v4
        with: { name: plan }
      - run: |
          bash tools/fbverify/scripts/install-deps.sh   # fbverify's runtime libraries
          chmod +x bin/fbverify && mkdir -p parts
          bin/fbverify run-shard jobs/shard-${{ matrix.shard }}.json --out parts/shard-${{ matrix.shard }}.part.json
      - uses: actions/upload-artifact@v4
        with: { name: "part-${{ matrix.shard }}", path: parts/ }

  merge:
    needs: shard
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git ca-certificates
      - uses: actions/checkout@v4
        with: { submodules: true }
      - uses: actions/download-artifact@v4
        with: { name: plan }
      - uses: actions/download-artifact@v4
        with: { pattern: "part-*", path: parts, merge-multiple: true }
      - run: |
          bash tools/fbverify/scripts/install-deps.sh
          chmod +x bin/fbverify
          bin/fbverify merge parts/*.part.json --cert merged.cert.json --report merged.html --junit merged.xml
          bin/fbverify check merged.cert.json
      - uses: actions/upload-artifact@v4
        if: always()
        with: { name: fbverify-merged, path: "merged.cert.json\nmerged.html\nmerged.xml" }
