# fbverify as a GitHub Action (docs/ci-gate.md): builds or installs fbverify, certifies gains
# files or replays certificates, uploads the reports, and fails the job unless every verdict is
# certified. Run it in a Debian 12 container (`container: debian:12`): fbverify builds against
# Debian 12's packages.
name: fbverify gate
description: Prove PID gains stable with fbverify (or replay its certificates) and fail unless certified.
inputs:
  command:
    description: "certify (the files are gains files) or check (the files are certificates)"
    required: true
  files:
    description: "the files, separated by spaces; globs are expanded"
    required: true
  model:
    description: "certify: the model file (default: each gains file's `model:`)"
    default: ""
  args:
    description: "more fbverify options, e.g. --time-limit 60 (certify) or --exact (check)"
    default: ""
  fbverify:
    description: "an fbverify already installed on the runner; empty: install `deb`, or build this action's source"
    default: ""
  deb:
    description: "an fbverify .deb (cpack -G DEB) to install instead of building"
    default: ""
  output-dir:
    description: "where the certificates and reports are written"
    default: fbverify-reports
  artifact-name:
    description: "the name of the uploaded artifact"
    default: fbverify-reports
outputs:
  exit-code:
    description: "fbverify's exit code for the first file that did not pass (0: all passed)"
    value: ${{ steps.gate.outputs.exit-code }}
runs:
  using: composite
  steps:
    - name: install fbverify
      shell: bash
      env:
        FBVERIFY_GIVEN: ${{ inputs.fbverify }}
        FBVERIFY_DEB: ${{ inputs.deb }}
      run: |
        if [ -n "$FBVERIFY_GIVEN" ]; then
          echo "FBVERIFY=$FBVERIFY_GIVEN" >>"$GITHUB_ENV"
        else
          echo "FBVERIFY=$(bash "$GITHUB_ACTION_PATH/scripts/ci-gate.sh" install "$RUNNER_TEMP/fbverify-build")" >>"$GITHUB_ENV"
        fi
    - name: fbverify ${{ inputs.command }}
      id: gate
      shell: bash
      env:
        COMMAND: ${{ inputs.command }}
        FILES: ${{ inputs.files }}
        OUT: ${{ inputs.output-dir }}
        FBVERIFY_MODEL: ${{ inputs.model }}
        FBVERIFY_ARGS: ${{ inputs.args }}
      run: |
        status=0
        # $FILES unquoted on purpose: split on spaces and globs expanded.
        bash "$GITHUB_ACTION_PATH/scripts/ci-gate.sh" "$COMMAND" "$OUT" $FILES || status=$?
        echo "exit-code=$status" >>"$GITHUB_OUTPUT"
    - name: upload the reports
      if: always()
      uses: actions/upload-artifact@v4
      with:
        name: ${{ inputs.artifact-name }}
        path: ${{ inputs.output-dir }}
        if-no-files-found: warn
    - name: fail unless certified
      if: always()
      shell: bash
      env:
        STATUS: ${{ steps.gate.outputs.exit-code }}
      run: exit "${STATUS:-4}"
