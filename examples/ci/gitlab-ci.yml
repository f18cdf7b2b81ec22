# GitLab CI: include from .gitlab-ci.yml (`include: local: examples/ci/gitlab-ci.yml`) of a repository holding
# tocert and its cases/ (and the committed reports/ of the default branch). The JUnit file feeds the merge
# request's test report widget; the report folders and diffs are job artifacts.
tocert-reports:
  image: python:3.11
  stage: test
  before_script:
    - apt-get update && apt-get install -y libpango-1.0-0 libpangoft2-1.0-0   # WeasyPrint
    - pip install .
    - git fetch --depth=1 origin "$CI_DEFAULT_BRANCH"
    - mkdir -p base && git archive FETCH_HEAD reports | tar -x -C base
  script:
    - bash examples/ci/ci-reports.sh out base/reports
  after_script:
    - cat out/summary.md || true
  artifacts:
    when: always
    paths:
      - out/
    reports:
      junit: out/junit.xml
    expire_in: 30 days
