// The public REST API, and nothing else: fetch with the tab's key, problem documents as errors,
// a lost connection announced and recovered, server-sent events read with fetch (so that the key
// goes in the Authorization header, which EventSource cannot send).

const KEY_ITEM = "auvsim.apiKey";
const FINAL = ["succeeded", "failed", "cancelled"];
const listeners = { connection: [], key: [] };

export class ApiError extends Error {
  constructor(problem, status) {
    super(problem.detail || problem.title || `HTTP ${status}`);
    this.problem = problem;
    this.status = status;
    this.field = problem.field || null;
  }
}

export class ConnectionLost extends Error {}

// One line for an error: a problem's title and detail, or the message.
export function explain(err) {
  if (err instanceof ApiError) return `${err.problem.title || "Error"}: ${err.message}`;
  return err.message || String(err);
}

export function on(kind, fn) {
  listeners[kind].push(fn);
}

function emit(kind, value) {
  for (const fn of listeners[kind]) fn(value);
}

export function apiKey() {
  return sessionStorage.getItem(KEY_ITEM);
}

export function setApiKey(key) {
  if (key) sessionStorage.setItem(KEY_ITEM, key);
  else sessionStorage.removeItem(KEY_ITEM);
}

let online = true;
let probing = null;

function connectionLost() {
  if (online) {
    online = false;
    emit("connection", false);
  }
  if (!probing) {
    probing = setInterval(async () => {
      try {
        const r = await fetch("/health", { cache: "no-store" });
        if (r.ok) {
          clearInterval(probing);
          probing = null;
          online = true;
          emit("connection", true);
        }
      } catch {
        /* still away: try again */
      }
    }, 2000);
  }
}

function headers(extra = {}) {
  const h = { ...extra };
  const key = apiKey();
  if (key) h.Authorization = `Bearer ${key}`;
  return h;
}

async function send(method, path, { body, query, headers: extra, raw } = {}) {
  let url = path;
  if (query) {
    const q = new URLSearchParams(Object.entries(query).filter(([, v]) => v !== undefined && v !== null));
    if ([...q].length) url += `?${q}`;
  }
  const init = { method, headers: headers(extra), cache: "no-store" };
  if (body !== undefined) {
    init.body = JSON.stringify(body);
    init.headers["Content-Type"] = "application/json";
  }
  let response;
  try {
    response = await fetch(url, init);
  } catch (err) {
    connectionLost();
    throw new ConnectionLost(`the service does not answer (${err.message}); retrying`);
  }
  if (response.status === 401) {
    emit("key", await problemOf(response));
    throw new ApiError({ title: "API key needed", detail: "this service needs an API key" }, 401);
  }
  if (!response.ok) {
    throw new ApiError(await problemOf(response), response.status);
  }
  if (raw) return response;
  if (response.status === 204) return null;
  const type = response.headers.get("content-type") || "";
  return type.includes("json") ? response.json() : response.text();
}

async function problemOf(response) {
  try {
    return await response.json();
  } catch {
    return { title: response.statusText, status: response.status, detail: `HTTP ${response.status}` };
  }
}

export const api = {
  get: (path, opts) => send("GET", path, opts),
  post: (path, body, opts = {}) => send("POST", path, { ...opts, body }),
  put: (path, body, opts = {}) => send("PUT", path, { ...opts, body }),
  del: (path, opts) => send("DELETE", path, opts),
  // a new job or study: its Idempotency-Key makes a repeated request return the first one's
  create: (path, body) => send("POST", path, { body, headers: { "Idempotency-Key": crypto.randomUUID() } }),
};

// Follow the server-sent events of a job or a study (`/jobs/{id}/events`, `/sweeps/{id}/events`, …):
// onEvent(kind, summary) for each progress and the end; resolves with the final summary. A dropped
// stream is reconnected (the summary carries the whole state).
export async function followEvents(path, onEvent, signal) {
  for (;;) {
    try {
      const response = await fetch(path, { headers: headers(), signal, cache: "no-store" });
      if (!response.ok) throw new ApiError(await problemOf(response), response.status);
      const reader = response.body.pipeThrough(new TextDecoderStream()).getReader();
      let buffer = "";
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        buffer += value;
        let cut;
        while ((cut = buffer.indexOf("\n\n")) >= 0) {
          const block = buffer.slice(0, cut);
          buffer = buffer.slice(cut + 2);
          let kind = "message";
          const data = [];
          for (const line of block.split("\n")) {
            if (line.startsWith("event:")) kind = line.slice(6).trim();
            else if (line.startsWith("data:")) data.push(line.slice(5).trim());
          }
          if (!data.length) continue;
          const summary = JSON.parse(data.join("\n"));
          onEvent(kind, summary);
          if (kind === "end" || FINAL.includes(summary.status)) return summary;
        }
      }
    } catch (err) {
      if (signal?.aborted) throw err;
      if (err instanceof ApiError) throw err;
      connectionLost();
      await new Promise((resolve) => setTimeout(resolve, 2000));
      continue; // reconnect: the next event repeats the job's state
    }
    await new Promise((resolve) => setTimeout(resolve, 500));
  }
}

// The file name a response's Content-Disposition gives (its UTF-8 form), or "".
function servedFilename(response) {
  const header = response.headers.get("content-disposition") || "";
  const exact = /filename\*=UTF-8''([^;]+)/.exec(header);
  return exact ? decodeURIComponent(exact[1]) : "";
}

// Save a response body as a file (downloads of the txt / csv / json tables); filename null: the
// server's (a simulator export, whose name the target decides).
export async function download(method, path, body, filename, query) {
  const response = await send(method, path, { body, query, raw: true });
  const blob = await response.blob();
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = filename ?? servedFilename(response);
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}
