# EXAMPLE of a scheduled CI job for the nightly recovery check
# (docs/campaigns.md, "The nightly check"; the baseline:
# results/baseline/README.md). It is not active in this repository: to use it on
# GitHub, copy it to .github/workflows/nightly.yml. The repository's own CI
# (.ci/run -> scripts/test.sh) does not run campaigns.
#
# Every night it builds dcmstress in Debian 12 (the platform the baseline was
# made on: the same compiler, Bullet and libm give byte-identical episodes),
# runs campaigns/nightly.toml (384 episodes, about 4 minutes on 2 cores) and
# compares its recovery.csv with the committed results/baseline/recovery.csv.
# `dcmstress check` exits with status 3 when a bin regresses, which fails the
# job; the JUnit file and the whole output folder are uploaded either way.

name: nightly recovery check

on:
  schedule:
    - cron: "17 3 * * *"        # every day at 03:17 UTC
  workflow_dispatch: {}         # and by hand

jobs:
  nightly:
    runs-on: ubuntu-latest
    container: debian:12        # scripts/install-deps.sh installs Debian 12 packages (as root)
    timeout-minutes: 60
    permissions:
      contents: read
      checks: write             # for the optional JUnit report step
    steps:
      - name: Tools for checkout
        run: apt-get update -q && apt-get install -y -q --no-install-recommends git ca-certificates

      - uses: actions/checkout@v4

      - name: Install dependencies
        run: bash scripts/install-deps.sh

      - name: Build (Release)
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"   # manifest.json records the commit
          cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
          cmake --build build -j "$(nproc)" --target dcmstress

      - name: Run the nightly campaign
        run: build/apps/dcmstress/dcmstress run campaigns/nightly.toml --out out/nightly -j "$(nproc)"

      - name: Check against the baseline
        run: |
          build/apps/dcmstress/dcmstress check out/nightly \
            --baseline results/baseline/recovery.csv --tolerance 0.1 --junit out/nightly/junit.xml

      - name: Upload the JUnit file and the results
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: nightly-${{ github.run_id }}
          path: out/nightly/
          if-no-files-found: warn

      # Optional: show the bins as test results on the run's page.
      - name: Publish the JUnit report
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: out/nightly/junit.xml
