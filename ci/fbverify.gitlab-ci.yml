# fbverify's CI gate for GitLab CI (docs/ci-gate.md), the counterpart of action.yml. Include this
# file and extend .fbverify-certify or .fbverify-check, giving FBVERIFY_FILES:
#
#   include:
#     - project: your-group/fbverify          # your GitLab copy of fbverify (GitLab cannot include
#       ref: v0.2.0                           # a local file from a submodule); or `remote:` with
#       file: ci/fbverify.gitlab-ci.yml       # the raw file's URL
#   certify:
#     extends: .fbverify-certify
#     variables: { FBVERIFY_FILES: my-gains.yaml, FBVERIFY_ARGS: --time-limit 60 }
#
# Variables: FBVERIFY_FILES (gains files or certificates, separated by spaces, globs expanded),
# FBVERIFY_MODEL, FBVERIFY_ARGS, FBVERIFY_SOURCE (fbverify's source tree, built in the job;
# default tools/fbverify), FBVERIFY_DEB (a .deb to install instead of building).
# The certificates and reports go to fbverify-reports/, kept as artifacts even when the job
# fails, with the JUnit files as the pipeline's test report.

.fbverify:
  image: debian:12
  variables:
    GIT_SUBMODULE_STRATEGY: recursive
    FBVERIFY_SOURCE: tools/fbverify
  before_script:
    - export FBVERIFY="$(bash "$FBVERIFY_SOURCE/scripts/ci-gate.sh" install build-fbverify)"
  artifacts:
    when: always
    paths: [fbverify-reports/]
    reports:
      junit: fbverify-reports/*.xml

.fbverify-certify:
  extends: .fbverify
  script:
    - bash "$FBVERIFY_SOURCE/scripts/ci-gate.sh" certify fbverify-reports $FBVERIFY_FILES

.fbverify-check:
  extends: .fbverify
  script:
    - bash "$FBVERIFY_SOURCE/scripts/ci-gate.sh" check fbverify-reports $FBVERIFY_FILES
