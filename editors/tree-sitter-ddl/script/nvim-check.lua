-- Run by script/nvim-check.sh inside `nvim --headless`: opens every file named in
-- $NVIM_CHECK_FILES (one path a line) with the ddl parser and highlights query found on
-- the runtimepath, attaches the tree-sitter highlighter, and prints one line per file whose
-- tree has an error, then a summary of the captures. Exits nvim with 1 on any error.
-- Written for Neovim 0.7 (Debian 12) and later.
local list = io.open(os.getenv('NVIM_CHECK_FILES')):read('*a')
local files = vim.split(list, '\n', { trimempty = true })
local counts, bad = {}, 0
local ok, err = pcall(function()
  local query = vim.treesitter.get_query and vim.treesitter.get_query('ddl', 'highlights')
    or vim.treesitter.query.get('ddl', 'highlights')
  for _, f in ipairs(files) do
    vim.cmd('edit ' .. vim.fn.fnameescape(f))
    local buf = vim.api.nvim_get_current_buf()
    local parser = vim.treesitter.get_parser(buf, 'ddl')
    local root = parser:parse()[1]:root()
    if root:has_error() then
      bad = bad + 1
      print('ERROR in ' .. f .. ' (read as ' .. vim.bo.fileencoding .. ')')
    end
    for id in query:iter_captures(root, buf, 0, -1) do
      local name = query.captures[id]
      counts[name] = (counts[name] or 0) + 1
    end
    vim.treesitter.highlighter.new(parser)
    vim.cmd('bwipeout')
  end
end)
if not ok then
  print('nvim-check failed: ' .. tostring(err))
  vim.cmd('cquit 1')
end
local names = vim.tbl_keys(counts)
table.sort(names)
local parts = {}
for _, n in ipairs(names) do
  table.insert(parts, n .. '=' .. counts[n])
end
print(string.format('neovim %s: %d files, %d with errors; captures: %s',
  tostring(vim.version().major) .. '.' .. vim.version().minor .. '.' .. vim.version().patch,
  #files, bad, table.concat(parts, ' ')))
if bad > 0 or #files == 0 or #names == 0 then
  vim.cmd('cquit 1')
end
vim.cmd('qall!')
