import { useEffect, useRef, useState } from "preact/hooks";

import type { UploadOptions } from "../../api/datasets-api";
import { NumberField } from "../../components/NumberField";
import { ProblemMessage } from "../../components/ProblemMessage";
import type { Busy, UploadFailure } from "./useSpinDecay";
import { useWriteAccess } from "../../app/identity";
import { parseDecimal } from "../../format/decimal-input";

interface UploadPanelProps {
  readonly busy: Busy;
  readonly failures: readonly UploadFailure[];
  readonly onUpload: (files: readonly File[], options: UploadOptions) => void;
  readonly onExample: () => void;
  readonly onDismissFailure: (index: number) => void;
}

const ACCEPT = ".csv,.tsv,.txt,.json,text/csv,application/json,text/plain";

/** The number in an optional positive field: undefined when empty, null when invalid. */
function optionalPositive(text: string): number | undefined | null {
  if (text.trim() === "") return undefined;
  const value = parseDecimal(text);
  return value !== null && value > 0 ? value : null;
}

/** Upload of measurement logs (drop or pick a file) and the built-in example dataset. */
export function UploadPanel({
  busy,
  failures,
  onUpload,
  onExample,
  onDismissFailure,
}: UploadPanelProps) {
  const input = useRef<HTMLInputElement>(null);
  const [dragging, setDragging] = useState(false);
  const [name, setName] = useState("");
  const [spinupThreshold, setSpinupThreshold] = useState("");
  const [maxGap, setMaxGap] = useState("");
  const disabled = busy === "upload" || busy === "example";

  // A file dropped next to the drop zone would make the browser leave the dashboard to show it.
  useEffect(() => {
    const keepPage = (event: DragEvent) => event.preventDefault();
    window.addEventListener("dragover", keepPage);
    window.addEventListener("drop", keepPage);
    return () => {
      window.removeEventListener("dragover", keepPage);
      window.removeEventListener("drop", keepPage);
    };
  }, []);

  const threshold = optionalPositive(spinupThreshold);
  const gap = optionalPositive(maxGap);
  const invalidSplitting = threshold === null || gap === null;

  const send = (fileList: FileList | null) => {
    const files = fileList ? [...fileList] : [];
    if (files.length === 0 || threshold === null || gap === null) return;
    onUpload(files, {
      name: name.trim() || undefined,
      spinupThresholdDegS: threshold,
      maxGapDays: gap,
    });
    if (input.current) input.current.value = "";
  };

  const write = useWriteAccess();
  return (
    <section class="card" aria-labelledby="upload-heading" data-testid="upload-panel">
      <h2 id="upload-heading">Measurement log</h2>
      <label
        class={dragging ? "dropzone dragging" : "dropzone"}
        data-testid="upload-dropzone"
        title={write.title}
        onDragEnter={(event) => {
          event.preventDefault();
          setDragging(true);
        }}
        onDragOver={(event) => {
          event.preventDefault();
          if (event.dataTransfer) event.dataTransfer.dropEffect = "copy";
        }}
        onDragLeave={() => setDragging(false)}
        onDrop={(event) => {
          event.preventDefault();
          setDragging(false);
          if (!disabled && write.allowed) send(event.dataTransfer?.files ?? null);
        }}
      >
        <input
          ref={input}
          type="file"
          accept={ACCEPT}
          multiple
          class="visually-hidden"
          disabled={disabled || invalidSplitting || !write.allowed}
          data-testid="upload-input"
          onChange={(event) => send(event.currentTarget.files)}
        />
        <span class="dropzone-title">
          {busy === "upload" ? "Uploading…" : "Drop a CSV or JSON log here"}
        </span>
        <span class="dropzone-hint">or click to choose a file</span>
      </label>
      <div class="field">
        <label for="dataset-name">Dataset name</label>
        <input
          id="dataset-name"
          type="text"
          placeholder="from the file name"
          value={name}
          maxLength={200}
          onInput={(event) => setName(event.currentTarget.value)}
        />
      </div>
      <details class="advanced" open={invalidSplitting}>
        <summary>Interval splitting</summary>
        <p class="hint">
          Logs without an <code>interval</code> column are split at spin-ups and at long gaps. Empty
          fields use the server's defaults.
        </p>
        <NumberField
          id="spinup-threshold"
          label="Spin-up rise (deg/s)"
          placeholder="default"
          value={spinupThreshold}
          error={threshold === null ? "Enter a rate greater than 0" : undefined}
          onInput={setSpinupThreshold}
        />
        <NumberField
          id="max-gap"
          label="Longest gap (days)"
          placeholder="default"
          value={maxGap}
          error={gap === null ? "Enter a duration greater than 0" : undefined}
          onInput={setMaxGap}
        />
      </details>
      <div class="or-divider">or</div>
      <button
        type="button"
        class="button secondary wide"
        disabled={disabled || !write.allowed}
        title={write.title}
        onClick={onExample}
        data-testid="example-button"
      >
        {busy === "example" ? "Loading example…" : "Load the Salyut-7 example"}
      </button>
      {failures.map((failure, index) => (
        <ProblemMessage
          key={`${failure.fileName}-${index}`}
          error={failure.error}
          context={failure.fileName}
          testId="upload-error"
          onDismiss={() => onDismissFailure(index)}
        />
      ))}
    </section>
  );
}
