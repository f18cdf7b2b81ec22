# GitHub Actions: copy to .github/workflows/tocert-reports.yml of a repository holding tocert and its cases/
# (and the committed reports/ of the default branch). Runs the cases, publishes the compliance audit as test
# results and the Markdown summary on the run page, uploads the report folders and the diffs against the
# default branch's committed reports.
name: tocert reports
on:
  push:
  pull_request:

jobs:
  reports:
    runs-on: ubuntu-latest
    permissions:
      contents: read
      checks: write          # the JUnit test report
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Install tocert (WeasyPrint needs Pango)
        run: |
          sudo apt-get update && sudo apt-get install -y libpango-1.0-0 libpangoft2-1.0-0
          pip install .
      - name: Reference reports of the default branch
        run: |
          git fetch --depth=1 origin "${{ github.event.repository.default_branch }}"
          mkdir -p base && git archive FETCH_HEAD reports | tar -x -C base
      - name: Run the cases, diff against the reference, verify the manifests
        run: bash examples/ci/ci-reports.sh out base/reports
      - name: Markdown summary on the run page
        if: always()
        run: cat out/summary.md >> "$GITHUB_STEP_SUMMARY" || true
      - name: Compliance audit as test results
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: out/junit.xml
          check_name: tocert compliance
      - name: Report folders and diffs
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: tocert-reports
          path: out/
