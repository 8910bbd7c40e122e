// The workbench's JSON API (docs/workbench.md): one request function that
// turns a 4xx/5xx answer into an Error carrying the server's message and
// problems, and counts the bytes received (for the page's performance figure).

export const received = { bytes: 0 };

export class ApiError extends Error {
  constructor(status, data) {
    super(data?.error ?? `HTTP ${status}`);
    this.status = status;
    this.problems = data?.problems ?? [];
  }
}

export async function request(method, url, body) {
  const response = await fetch(url, {
    method,
    headers: body === undefined ? {} : { 'Content-Type': 'application/json' },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const text = await response.text();
  received.bytes += text.length;
  let data;
  try {
    data = text ? JSON.parse(text) : {};
  } catch {
    data = { error: text };
  }
  if (!response.ok) throw new ApiError(response.status, data);
  return data;
}

export const get = (url) => request('GET', url);
export const post = (url, body) => request('POST', url, body);
