# Open Job Description job template (the job format of AWS Deadline Cloud) that renders a
# ryanrender shot as chunks of frames. docs/farm.md explains it; tests/farm checks it with
# openjd-cli (`openjd check`, and `openjd run` on 3 frames compared with a direct render).
#
#   openjd run tools/farm/ryanrender.openjd.yaml \
#     -p ShotFile=scenes/demo/shot.yaml -p OutputDir=frames -p Frames=1-24 -p ChunkSize=4
#
# Each task is one chunk: `ryanrender SHOT -o OUT --frames A-B --skip-existing --progress openjd`. Frames are
# independent and written atomically, so a task that fails or is killed can simply run again:
# the frames it finished are skipped.
specificationVersion: 'jobtemplate-2023-09'
# CHUNK[INT] task parameters (several frames per task) come from this extension.
extensions: [TASK_CHUNKING]
name: "ryanrender {{RawParam.ShotFile}} frames {{Param.Frames}}"
description: Renders a ryanrender shot, a chunk of frames per task; each task is safe to retry.
parameterDefinitions:
- name: ShotFile
  type: PATH
  objectType: FILE
  dataFlow: IN
  description: The shot (shot.yaml) or a glTF scene to render.
  # userInterface: what Deadline Cloud's submitter (and any OpenJD front end) shows.
  userInterface:
    control: CHOOSE_INPUT_FILE
    label: Shot or scene
    groupLabel: Input and output
    fileFilters:
    - label: ryanrender shots and glTF scenes
      patterns: ["*.yaml", "*.yml", "*.gltf", "*.glb"]
    - label: All files
      patterns: ["*"]
- name: OutputDir
  type: PATH
  objectType: DIRECTORY
  dataFlow: OUT
  description: Folder the frames are written to (created if missing).
  userInterface:
    control: CHOOSE_DIRECTORY
    label: Output folder
    groupLabel: Input and output
- name: Frames
  type: STRING
  default: "1-24"
  minLength: 1
  description: >-
    Frames to render, an Open Job Description range expression: "1-240", "12", "1-10,20-30".
    A stepped range ("1-240:10") gives one frame per task, since a chunk is a run of
    consecutive frames.
  userInterface:
    control: LINE_EDIT
    label: Frames
    groupLabel: Frames
- name: ChunkSize
  type: INT
  default: 4
  minValue: 1
  description: Frames per task. Larger chunks amortise loading the scene and building the BVH.
  userInterface:
    control: SPIN_BOX
    label: Frames per task
    groupLabel: Frames
    singleStepDelta: 1
- name: ExtraArgs
  type: STRING
  default: ""
  description: >-
    More ryanrender options, split on spaces, e.g. "--resolution 320x180 --spp 4 --format png".
  userInterface:
    control: LINE_EDIT
    label: Extra options
    groupLabel: ryanrender
- name: Executable
  type: STRING
  default: ryanrender
  minLength: 1
  description: The ryanrender program; a name on the worker's PATH or an absolute path.
  userInterface:
    control: LINE_EDIT
    label: ryanrender program
    groupLabel: ryanrender
steps:
- name: Render
  parameterSpace:
    taskParameterDefinitions:
    - name: Frame
      type: CHUNK[INT]
      range: "{{Param.Frames}}"
      chunks:
        defaultTaskCount: "{{Param.ChunkSize}}"
        # ryanrender's --frames takes A-B, so a chunk must be consecutive frames.
        rangeConstraint: CONTIGUOUS
  script:
    embeddedFiles:
    - name: Run
      type: TEXT
      runnable: true
      data: |
        #!/usr/bin/env bash
        # Arguments: EXECUTABLE SHOT OUTPUT_DIR CHUNK EXTRA_ARGS; CHUNK is "A-B". The exit
        # code passes through: 0 done, 1 failed (retry), 2 bad input (a retry fails the same
        # way: fix the job). --progress openjd prints openjd_progress / openjd_status lines,
        # the task's progress bar and status in Deadline Cloud.
        set -euo pipefail
        read -r -a extra <<< "$5"   # ExtraArgs, split on spaces (no globbing)
        exec "$1" "$2" -o "$3" --frames "$4" --skip-existing --progress openjd "${extra[@]}"
    actions:
      onRun:
        command: bash
        args:
        - "{{Task.File.Run}}"
        - "{{Param.Executable}}"
        - "{{Param.ShotFile}}"
        - "{{Param.OutputDir}}"
        - "{{Task.Param.Frame}}"
        - "{{Param.ExtraArgs}}"
