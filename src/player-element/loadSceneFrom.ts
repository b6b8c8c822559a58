import { parseSceneText, type LoadResult } from '../core/index.ts';

/** Fetches a scene file and loads it; a failed fetch is an error at path '' like any other. */
export async function loadSceneFrom(url: string, signal?: AbortSignal): Promise<LoadResult> {
  let text: string;
  try {
    const response = await fetch(url, { signal });
    if (!response.ok) {
      return failed(`${url} could not be fetched: ${response.status} ${response.statusText}`);
    }
    text = await response.text();
  } catch (e) {
    if (signal?.aborted) throw e;
    return failed(`${url} could not be fetched: ${e instanceof Error ? e.message : String(e)}`);
  }
  return parseSceneText(text);
}

function failed(message: string): LoadResult {
  return { ok: false, errors: [{ path: '', message: message.trim() }] };
}
