import { downloadText } from "../browser/download";

interface DownloadButtonProps {
  /** What the button says ("Export CSV", "Map CSV"). */
  readonly label: string;
  readonly fileName: string;
  readonly mimeType: string;
  /** The file's text, built when the analyst clicks. */
  readonly text: () => string;
  readonly testId: string;
}

/** A button that offers what is on screen as a file, built in the browser. */
export function DownloadButton({ label, fileName, mimeType, text, testId }: DownloadButtonProps) {
  return (
    <button
      type="button"
      class="button secondary"
      data-testid={testId}
      onClick={() => downloadText(fileName, mimeType, text())}
    >
      {label}
    </button>
  );
}
