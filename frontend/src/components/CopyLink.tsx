// "Copy link": the address of the result on screen, to paste into a message. The link is also
// the button's data and tooltip, so it can be read where the clipboard is not available.

import { useEffect, useState } from "preact/hooks";

import { linkTo } from "../app/routing";

type Copied = "idle" | "copied" | "failed";

export function CopyLink({
  hash,
  testId = "copy-link",
}: {
  readonly hash: string;
  readonly testId?: string;
}) {
  const [copied, setCopied] = useState<Copied>("idle");
  const link = linkTo(hash);
  useEffect(() => setCopied("idle"), [link]);
  const copy = () => {
    // The Clipboard API exists only in secure contexts (https, localhost).
    const clipboard = navigator.clipboard as Clipboard | undefined;
    if (clipboard === undefined) {
      setCopied("failed");
      return;
    }
    clipboard.writeText(link).then(
      () => setCopied("copied"),
      () => setCopied("failed"),
    );
  };
  return (
    <span class="copy-link">
      <button
        type="button"
        class="button secondary"
        data-testid={testId}
        data-link={link}
        title={`Copy the address of this result: ${link}`}
        onClick={copy}
      >
        {copied === "copied" ? "Link copied" : "Copy link"}
      </button>
      {copied === "failed" && (
        <input
          class="copy-link-text"
          type="text"
          readOnly
          value={link}
          aria-label="Link to this result"
          onFocus={(event) => event.currentTarget.select()}
        />
      )}
    </span>
  );
}
